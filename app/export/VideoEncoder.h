#pragma once
#include <cstdint>
#include <memory>
#include <string>

namespace lucent {

struct VideoOptions {
    int width = 0, height = 0;   // even numbers (yuv420p); the encoder refuses odd sizes with a clear error
    int fpsNumerator = 30, fpsDenominator = 1;
    int crf = 18;                 // x264 constant rate factor 0-51 (used when bitrate == 0)
    long long bitrate = 0;        // bits per second; > 0 replaces CRF
};

/// H.264 (libx264, else FFmpeg's default H.264 encoder) in MP4, yuv420p. Writes to a temporary
/// file beside `path` (same folder, hidden name) and renames it into place in finish(), so a
/// failed or cancelled export leaves no half-written file under the final name; the destructor
/// without finish() removes the temporary. Deterministic: the same frames give the same file
/// bytes (x264 with a fixed thread count and its deterministic flag, bit-exact swscale).
///
/// Colour: RGBA is taken as sRGB-encoded and converted with BT.709 coefficients to limited
/// (TV) range yuv420p, and the stream is tagged BT.709 (primaries, transfer, matrix) with
/// limited range, which is what players assume for H.264; VideoReader undoes exactly that.
class VideoEncoder
{
public:
    VideoEncoder();
    ~VideoEncoder();
    VideoEncoder(const VideoEncoder&) = delete;
    VideoEncoder& operator=(const VideoEncoder&) = delete;

    bool open(const std::string& path, const VideoOptions& options, std::string* error);
    /// RGBA8 pixels, rows top-down unless bottomUp (GL readback order), width*4 bytes a row.
    bool addFrame(const std::uint8_t* rgba, bool bottomUp, std::string* error);
    bool finish(std::string* error);
    /// Abandons the encode and removes the temporary; the final path is never touched.
    void cancel();
    int framesWritten() const;

private:
    /// Sets *error (when given), cancels, and returns false: every failure ends the encode.
    bool abandon(std::string message, std::string* error);

    struct State;
    std::unique_ptr<State> m_state;
    int m_frames = 0;
};

} // namespace lucent
