#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace lucent {

/// Decodes a video file with libavformat/libavcodec into RGBA8 frames (top-down rows), for
/// tests and for checking exports. YUV is converted with the matrix and range the stream is
/// tagged with (BT.601 when untagged), so VideoEncoder's output round-trips.
class VideoReader
{
public:
    VideoReader();
    ~VideoReader();
    VideoReader(const VideoReader&) = delete;
    VideoReader& operator=(const VideoReader&) = delete;

    bool open(const std::string& path, std::string* error);
    int width() const;
    int height() const;
    double fps() const;            // the stream's average frame rate
    double durationSeconds() const;
    std::string codecName() const; // e.g. "h264"
    std::string pixelFormatName() const; // e.g. "yuv420p"
    /// The next frame, RGBA8 top-down; false at the end.
    bool readFrame(std::vector<std::uint8_t>& rgba);

private:
    struct State;
    std::unique_ptr<State> m_state;
};

} // namespace lucent
