#include "VideoReader.h"

#include "FfmpegHandles.h"

extern "C" {
#include <libavutil/pixdesc.h>
}

namespace lucent {

struct VideoReader::State {
    ffmpeg::InputContext format;
    ffmpeg::CodecContext codec;
    AVStream* stream = nullptr; // owned by format
    ffmpeg::Frame frame;
    ffmpeg::Packet packet;
    ffmpeg::Sws sws;
    bool draining = false; // the demuxer is done; the decoder is being flushed
    bool ended = false;

    /// The decoded frame's conversion, set up again when its size, format or colour tags change.
    int swsWidth = 0, swsHeight = 0, swsFormat = -1, swsSpace = -1, swsRange = -1, swsChroma = -1;

    /// Decodes the next frame into `frame`; false at the end or on a decoding error.
    bool decodeNext()
    {
        for (;;) {
            int rc = avcodec_receive_frame(codec.get(), frame.get());
            if (rc == 0)
                return true;
            if (rc != AVERROR(EAGAIN))
                return false; // AVERROR_EOF after the flush, or a broken stream
            if (draining)
                return false;
            rc = av_read_frame(format.get(), packet.get());
            if (rc < 0) {
                draining = true;
                avcodec_send_packet(codec.get(), nullptr);
                continue;
            }
            if (packet->stream_index == stream->index)
                avcodec_send_packet(codec.get(), packet.get());
            av_packet_unref(packet.get());
        }
    }

    bool convert(std::vector<std::uint8_t>& rgba)
    {
        const AVFrame& f = *frame;
        const int space = f.colorspace;
        const int range = f.color_range;
        const int chroma = f.chroma_location;
        if (!sws || f.width != swsWidth || f.height != swsHeight || f.format != swsFormat || space != swsSpace ||
            range != swsRange || chroma != swsChroma) {
            sws = ffmpeg::makeConverter(f.width, f.height, AVPixelFormat(f.format), AV_PIX_FMT_RGBA,
                                        f.chroma_location, true);
            if (!sws)
                return false;
            // sws_getCoefficients maps AVColorSpace values (BT.709, BT.601, ...) to its tables
            // and falls back to BT.601 for unspecified ones, as players do.
            const int* matrix = sws_getCoefficients(space == AVCOL_SPC_UNSPECIFIED ? SWS_CS_DEFAULT : space);
            const int fullRange = range == AVCOL_RANGE_JPEG ? 1 : 0;
            sws_setColorspaceDetails(sws.get(), matrix, fullRange, matrix, 1, 0, 1 << 16, 1 << 16);
            swsWidth = f.width;
            swsHeight = f.height;
            swsFormat = f.format;
            swsSpace = space;
            swsRange = range;
            swsChroma = chroma;
        }
        rgba.resize(std::size_t(f.width) * std::size_t(f.height) * 4);
        std::uint8_t* out[1] = {rgba.data()};
        const int outStride[1] = {f.width * 4};
        sws_scale(sws.get(), f.data, f.linesize, 0, f.height, out, outStride);
        return true;
    }
};

VideoReader::VideoReader() = default;
VideoReader::~VideoReader() = default;

bool VideoReader::open(const std::string& path, std::string* error)
{
    std::string ignored;
    std::string& err = error ? *error : ignored;
    m_state.reset();
    auto state = std::make_unique<State>();

    // Only local files: a playlist or reference movie must not make the reader fetch URLs.
    AVDictionary* options = nullptr;
    av_dict_set(&options, "protocol_whitelist", "file", 0);
    AVFormatContext* format = nullptr;
    int rc = avformat_open_input(&format, ffmpeg::fileUrl(path).c_str(), nullptr, &options);
    av_dict_free(&options);
    if (rc < 0) {
        err = "cannot open " + path + ": " + ffmpeg::errorText(rc);
        return false;
    }
    state->format.reset(format);
    rc = avformat_find_stream_info(format, nullptr);
    if (rc < 0) {
        err = "cannot read " + path + ": " + ffmpeg::errorText(rc);
        return false;
    }
    const AVCodec* decoder = nullptr;
    int index = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, &decoder, 0);
    if (index < 0 || !decoder) {
        err = index == AVERROR_DECODER_NOT_FOUND ? path + ": no decoder for its video stream"
                                                 : path + " has no video stream";
        return false;
    }
    state->stream = format->streams[index];
    state->codec.reset(avcodec_alloc_context3(decoder));
    state->frame.reset(av_frame_alloc());
    state->packet.reset(av_packet_alloc());
    if (!state->codec || !state->frame || !state->packet) {
        err = "out of memory opening " + path;
        return false;
    }
    rc = avcodec_parameters_to_context(state->codec.get(), state->stream->codecpar);
    if (rc >= 0)
        rc = avcodec_open2(state->codec.get(), decoder, nullptr);
    if (rc < 0) {
        err = "cannot open the " + std::string(decoder->name) + " decoder for " + path + ": " + ffmpeg::errorText(rc);
        return false;
    }
    m_state = std::move(state);
    return true;
}

int VideoReader::width() const { return m_state ? m_state->stream->codecpar->width : 0; }

int VideoReader::height() const { return m_state ? m_state->stream->codecpar->height : 0; }

double VideoReader::fps() const
{
    if (!m_state)
        return 0.0;
    AVRational rate = m_state->stream->avg_frame_rate;
    if (rate.num == 0 || rate.den == 0)
        rate = m_state->stream->r_frame_rate;
    return rate.den ? av_q2d(rate) : 0.0;
}

double VideoReader::durationSeconds() const
{
    if (!m_state)
        return 0.0;
    const AVStream& s = *m_state->stream;
    if (s.duration != AV_NOPTS_VALUE)
        return double(s.duration) * av_q2d(s.time_base);
    const AVFormatContext& f = *m_state->format;
    return f.duration != AV_NOPTS_VALUE ? double(f.duration) / AV_TIME_BASE : 0.0;
}

std::string VideoReader::codecName() const
{
    return m_state ? avcodec_get_name(m_state->stream->codecpar->codec_id) : "";
}

std::string VideoReader::pixelFormatName() const
{
    if (!m_state)
        return {};
    const char* name = av_get_pix_fmt_name(AVPixelFormat(m_state->stream->codecpar->format));
    return name ? name : "";
}

bool VideoReader::readFrame(std::vector<std::uint8_t>& rgba)
{
    if (!m_state || m_state->ended)
        return false;
    if (!m_state->decodeNext() || !m_state->convert(rgba)) {
        m_state->ended = true;
        return false;
    }
    return true;
}

} // namespace lucent
