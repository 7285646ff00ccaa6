#pragma once
// Owning handles for the FFmpeg objects the video writer and reader hold, so every early return
// frees what was allocated (FFmpeg's C API has no destructors).
#include <memory>
#include <string>

extern "C" {
#include <libavutil/opt.h>
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

namespace lucent::ffmpeg {

struct CodecContextDeleter {
    void operator()(AVCodecContext* c) const { avcodec_free_context(&c); }
};
struct FrameDeleter {
    void operator()(AVFrame* f) const { av_frame_free(&f); }
};
struct PacketDeleter {
    void operator()(AVPacket* p) const { av_packet_free(&p); }
};
struct SwsDeleter {
    void operator()(SwsContext* s) const { sws_freeContext(s); }
};
/// An output context: closes its file (if opened) before freeing the context.
struct OutputContextDeleter {
    void operator()(AVFormatContext* f) const
    {
        if (f->pb && !(f->oformat->flags & AVFMT_NOFILE))
            avio_closep(&f->pb);
        avformat_free_context(f);
    }
};
/// An input context from avformat_open_input, which has its own close function.
struct InputContextDeleter {
    void operator()(AVFormatContext* f) const { avformat_close_input(&f); }
};

using CodecContext = std::unique_ptr<AVCodecContext, CodecContextDeleter>;
using Frame = std::unique_ptr<AVFrame, FrameDeleter>;
using Packet = std::unique_ptr<AVPacket, PacketDeleter>;
using Sws = std::unique_ptr<SwsContext, SwsDeleter>;
using OutputContext = std::unique_ptr<AVFormatContext, OutputContextDeleter>;
using InputContext = std::unique_ptr<AVFormatContext, InputContextDeleter>;

/// FFmpeg's text for an AVERROR code.
inline std::string errorText(int code)
{
    char text[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(code, text, sizeof text);
    return text;
}

/// A same-size colour conversion, bit-exact and accurately rounded (the same pixels give the same
/// result on every CPU), with the 4:2:0 chroma samples sited at `chroma` on its YUV side (source
/// or destination) instead of swscale's centred default. Null on failure.
inline Sws makeConverter(int width, int height, AVPixelFormat from, AVPixelFormat to, AVChromaLocation chroma,
                         bool chromaOnSource)
{
    Sws sws(sws_alloc_context());
    if (!sws)
        return nullptr;
    SwsContext* c = sws.get();
    av_opt_set_int(c, "srcw", width, 0);
    av_opt_set_int(c, "srch", height, 0);
    av_opt_set_int(c, "dstw", width, 0);
    av_opt_set_int(c, "dsth", height, 0);
    av_opt_set_int(c, "src_format", from, 0);
    av_opt_set_int(c, "dst_format", to, 0);
    // Bicubic with full-resolution chroma on the RGB side measured best on sharp colour edges.
    av_opt_set_int(c, "sws_flags",
                   SWS_BICUBIC | SWS_ACCURATE_RND | SWS_BITEXACT | (chromaOnSource ? SWS_FULL_CHR_H_INT : SWS_FULL_CHR_H_INP),
                   0);
    int x = 0, y = 0;
    if (chroma != AVCHROMA_LOC_UNSPECIFIED && avcodec_enum_to_chroma_pos(&x, &y, chroma) == 0) {
        av_opt_set_int(c, chromaOnSource ? "src_h_chr_pos" : "dst_h_chr_pos", x, 0);
        av_opt_set_int(c, chromaOnSource ? "src_v_chr_pos" : "dst_v_chr_pos", y, 0);
    }
    if (sws_init_context(c, nullptr, nullptr) < 0)
        return nullptr;
    return sws;
}

/// A local path as an FFmpeg URL: the explicit file: protocol, so a name with a colon
/// ("take:2.mp4") is never read as another protocol.
inline std::string fileUrl(const std::string& path) { return "file:" + path; }

} // namespace lucent::ffmpeg
