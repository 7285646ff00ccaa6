#include "VideoEncoder.h"

#include "FfmpegHandles.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <sys/stat.h>
#include <unistd.h>

namespace lucent {

namespace {
// x264's output depends on its thread count (frame threads change the lookahead), so a fixed
// count, not one per CPU, keeps the bytes the same on every machine; its deterministic mode
// (x264's default, also set explicitly below) makes the threaded result repeatable.
constexpr int kX264Threads = 4;

/// Creates an empty hidden file beside `path` (".name.XXXXXX"); empty with *error on failure.
std::string createTemporary(const std::string& path, std::string* error)
{
    namespace fs = std::filesystem;
    fs::path target(path);
    fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    std::string hidden = ".";
    hidden += target.filename().string();
    hidden += ".XXXXXX";
    std::string name = (dir / hidden).string();
    int fd = mkstemp(name.data());
    if (fd < 0) {
        *error = "cannot write " + path + ": " + std::strerror(errno);
        return {};
    }
    ::fchmod(fd, 0644); // mkstemp's 0600 would make the export private to its writer
    ::close(fd);
    return name;
}

/// Flushes a closed file's data to disk, so the rename never exposes a file whose bytes are
/// still only in the page cache.
bool syncFile(const std::string& path)
{
    int fd = ::open(path.c_str(), O_RDONLY);
    if (fd < 0)
        return false;
    bool ok = ::fsync(fd) == 0;
    return ::close(fd) == 0 && ok;
}

/// Where the error text goes: the caller's string, or a scratch one when it passed none.
std::string& errorSink(std::string* error, std::string& scratch) { return error ? *error : scratch; }

const AVCodec* findH264Encoder()
{
    if (const AVCodec* x264 = avcodec_find_encoder_by_name("libx264"))
        return x264;
    return avcodec_find_encoder(AV_CODEC_ID_H264);
}
} // namespace

struct VideoEncoder::State {
    std::string finalPath;
    std::string tempPath;
    VideoOptions options;
    ffmpeg::OutputContext format;
    ffmpeg::CodecContext codec;
    AVStream* stream = nullptr; // owned by format
    ffmpeg::Frame frame;
    ffmpeg::Packet packet;
    ffmpeg::Sws sws;

    std::string writeError(int code) const { return "cannot write " + finalPath + ": " + ffmpeg::errorText(code); }

    /// Sends `input` (null flushes) and writes every packet the encoder gives back.
    bool encode(const AVFrame* input, std::string* error)
    {
        int rc = avcodec_send_frame(codec.get(), input);
        if (rc < 0) {
            *error = "cannot encode frame: " + ffmpeg::errorText(rc);
            return false;
        }
        for (;;) {
            rc = avcodec_receive_packet(codec.get(), packet.get());
            if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF)
                return true;
            if (rc < 0) {
                *error = "cannot encode frame: " + ffmpeg::errorText(rc);
                return false;
            }
            // Every frame lasts one tick of 1/fps; without it the last frame has no length
            // and the file is one frame short in duration.
            if (packet->duration == 0)
                packet->duration = 1;
            av_packet_rescale_ts(packet.get(), codec->time_base, stream->time_base);
            packet->stream_index = stream->index;
            rc = av_interleaved_write_frame(format.get(), packet.get()); // unrefs the packet
            if (rc < 0) {
                *error = writeError(rc);
                return false;
            }
        }
    }
};

VideoEncoder::VideoEncoder() = default;

VideoEncoder::~VideoEncoder() { cancel(); }

int VideoEncoder::framesWritten() const { return m_frames; }

bool VideoEncoder::abandon(std::string message, std::string* error)
{
    std::string scratch;
    errorSink(error, scratch) = std::move(message);
    cancel();
    return false;
}

void VideoEncoder::cancel()
{
    if (!m_state)
        return;
    std::string temp = m_state->tempPath;
    m_state.reset(); // closes the file before it goes
    ::unlink(temp.c_str());
}

bool VideoEncoder::open(const std::string& path, const VideoOptions& options, std::string* error)
{
    std::string scratch;
    std::string& err = errorSink(error, scratch);
    cancel();
    m_frames = 0;

    if (options.width <= 0 || options.height <= 0 || options.width % 2 || options.height % 2) {
        err = "video size " + std::to_string(options.width) + "x" + std::to_string(options.height) +
              " is not allowed: yuv420p needs a positive, even width and height";
        return false;
    }
    if (options.fpsNumerator <= 0 || options.fpsDenominator <= 0) {
        err = "frame rate " + std::to_string(options.fpsNumerator) + "/" + std::to_string(options.fpsDenominator) +
              " is not positive";
        return false;
    }
    if (options.bitrate < 0 || (options.bitrate == 0 && (options.crf < 0 || options.crf > 51))) {
        err = options.bitrate < 0 ? "bitrate is negative"
                                  : "CRF " + std::to_string(options.crf) + " is outside 0-51";
        return false;
    }
    // FFmpeg's default level prints x264's statistics to stderr on every encode; quieten it
    // only where the program has not chosen a level itself.
    if (av_log_get_level() == AV_LOG_INFO)
        av_log_set_level(AV_LOG_ERROR);
    const AVCodec* encoder = findH264Encoder();
    if (!encoder) {
        err = "no H.264 encoder in this FFmpeg";
        return false;
    }
    const bool x264 = std::strcmp(encoder->name, "libx264") == 0;

    auto state = std::make_unique<State>();
    state->finalPath = path;
    state->options = options;
    state->tempPath = createTemporary(path, &err);
    if (state->tempPath.empty())
        return false;
    m_state = std::move(state); // from here cancel() removes the temporary on any failure
    State& s = *m_state;
    auto fail = [&](std::string message) { return abandon(std::move(message), error); };
    const std::string url = ffmpeg::fileUrl(s.tempPath);

    // The temporary's name has no .mp4 suffix, so the muxer is named rather than guessed.
    AVFormatContext* format = nullptr;
    int rc = avformat_alloc_output_context2(&format, nullptr, "mp4", url.c_str());
    if (rc < 0 || !format)
        return fail("cannot set up the MP4 muxer: " + ffmpeg::errorText(rc));
    s.format.reset(format);

    s.codec.reset(avcodec_alloc_context3(encoder));
    s.frame.reset(av_frame_alloc());
    s.packet.reset(av_packet_alloc());
    if (!s.codec || !s.frame || !s.packet)
        return fail("out of memory setting up the H.264 encoder");
    AVCodecContext& c = *s.codec;
    c.width = options.width;
    c.height = options.height;
    c.pix_fmt = AV_PIX_FMT_YUV420P;
    c.time_base = AVRational{options.fpsDenominator, options.fpsNumerator};
    c.framerate = AVRational{options.fpsNumerator, options.fpsDenominator};
    c.sample_aspect_ratio = AVRational{1, 1};
    c.color_range = AVCOL_RANGE_MPEG;
    c.colorspace = AVCOL_SPC_BT709;
    c.color_primaries = AVCOL_PRI_BT709;
    c.color_trc = AVCOL_TRC_BT709;
    c.chroma_sample_location = AVCHROMA_LOC_LEFT;
    c.thread_count = x264 ? kX264Threads : 1;
    if (s.format->oformat->flags & AVFMT_GLOBALHEADER)
        c.flags |= AV_CODEC_FLAG_GLOBAL_HEADER; // MP4 keeps SPS/PPS in the avcC box

    AVDictionary* codecOptions = nullptr;
    if (options.bitrate > 0) {
        c.bit_rate = options.bitrate;
    } else if (x264) {
        av_dict_set_int(&codecOptions, "crf", options.crf, 0);
    } else {
        // Other encoders have no CRF: about 0.15 bits a pixel, a good-quality rate for H.264.
        c.bit_rate = static_cast<long long>(0.15 * options.width * options.height * av_q2d(c.framerate));
    }
    // Pictures of 128x128 pixels or fewer without x264's vector code: at 96x64 it reads
    // uninitialised memory and the bytes came out differently with the heap's contents
    // (glibc's MALLOC_PERTURB_ showed it); 96x96, 128x64 and larger sizes up to 320x192
    // encoded alike under any heap. Speed does not matter at such sizes.
    if (x264)
        av_dict_set(&codecOptions, "x264-params",
                    options.width * options.height <= 128 * 128 ? "non-deterministic=0:no-asm=1" : "non-deterministic=0", 0);
    rc = avcodec_open2(&c, encoder, &codecOptions);
    av_dict_free(&codecOptions);
    if (rc < 0)
        return fail(std::string("cannot open the H.264 encoder ") + encoder->name + ": " + ffmpeg::errorText(rc));

    s.stream = avformat_new_stream(s.format.get(), nullptr);
    if (!s.stream)
        return fail("out of memory setting up the MP4 muxer");
    rc = avcodec_parameters_from_context(s.stream->codecpar, &c);
    if (rc < 0)
        return fail("cannot set up the MP4 stream: " + ffmpeg::errorText(rc));
    s.stream->time_base = c.time_base; // a hint; the muxer may choose a finer one in write_header
    s.stream->avg_frame_rate = c.framerate;

    rc = avio_open(&s.format->pb, url.c_str(), AVIO_FLAG_WRITE);
    if (rc < 0)
        return fail(s.writeError(rc));
    AVDictionary* muxerOptions = nullptr;
    // The index goes first (a second pass in the trailer) so players can start before the
    // whole file has arrived.
    av_dict_set(&muxerOptions, "movflags", "+faststart", 0);
    rc = avformat_write_header(s.format.get(), &muxerOptions);
    av_dict_free(&muxerOptions);
    if (rc < 0)
        return fail(s.writeError(rc));

    AVFrame& f = *s.frame;
    f.format = c.pix_fmt;
    f.width = c.width;
    f.height = c.height;
    f.color_range = c.color_range;
    f.colorspace = c.colorspace;
    f.color_primaries = c.color_primaries;
    f.color_trc = c.color_trc;
    f.chroma_location = c.chroma_sample_location;
    rc = av_frame_get_buffer(&f, 0);
    if (rc < 0)
        return fail("cannot allocate a video frame: " + ffmpeg::errorText(rc));

    s.sws = ffmpeg::makeConverter(c.width, c.height, AV_PIX_FMT_RGBA, AV_PIX_FMT_YUV420P, c.chroma_sample_location,
                                  false);
    if (!s.sws)
        return fail("cannot set up the RGBA to yuv420p conversion");
    const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
    // Full-range RGB in, limited-range BT.709 out, matching the tags set on the stream above.
    sws_setColorspaceDetails(s.sws.get(), bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
    return true;
}

bool VideoEncoder::addFrame(const std::uint8_t* rgba, bool bottomUp, std::string* error)
{
    if (!m_state)
        return abandon("the video encoder is not open", error);
    State& s = *m_state;
    // The encoder may still hold a reference to the last frame's buffers.
    int rc = av_frame_make_writable(s.frame.get());
    if (rc < 0)
        return abandon("cannot allocate a video frame: " + ffmpeg::errorText(rc), error);
    const int w = s.options.width, h = s.options.height;
    const int rowBytes = w * 4;
    // GL readback rows run bottom-up: start at the last row and step backwards (the encoder
    // test checks this gives the same bytes as the picture handed over top-down).
    const std::uint8_t* source = bottomUp ? rgba + std::ptrdiff_t(h - 1) * rowBytes : rgba;
    const int stride = bottomUp ? -rowBytes : rowBytes;
    sws_scale(s.sws.get(), &source, &stride, 0, h, s.frame->data, s.frame->linesize);
    s.frame->pts = m_frames;
    std::string encodeError;
    if (!s.encode(s.frame.get(), &encodeError))
        return abandon(std::move(encodeError), error);
    ++m_frames;
    return true;
}

bool VideoEncoder::finish(std::string* error)
{
    if (!m_state)
        return abandon("the video encoder is not open", error);
    State& s = *m_state;
    auto fail = [&](std::string message) { return abandon(std::move(message), error); };
    if (m_frames == 0)
        return fail("no frames were added to " + s.finalPath);
    std::string encodeError;
    if (!s.encode(nullptr, &encodeError))
        return fail(std::move(encodeError));
    int rc = av_write_trailer(s.format.get());
    if (rc < 0)
        return fail(s.writeError(rc));
    rc = avio_closep(&s.format->pb); // reports a failed final flush (a full disk)
    if (rc < 0)
        return fail(s.writeError(rc));
    if (!syncFile(s.tempPath))
        return fail("cannot write " + s.finalPath + ": " + std::strerror(errno));
    if (std::rename(s.tempPath.c_str(), s.finalPath.c_str()) != 0)
        return fail("cannot replace " + s.finalPath + ": " + std::strerror(errno));
    m_state.reset(); // renamed: nothing left to remove
    return true;
}

} // namespace lucent
