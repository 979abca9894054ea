#pragma once
// The frames of a video file, for `monoscan import video`. OpenCV's videoio reads them, in a
// module loaded on first use (video_module.hpp), not linked into the binary: Debian's videoio
// pulls in FFmpeg and GStreamer, about 100 shared libraries that the dynamic loader would map
// and relocate before the main() of every command (docs/design-notes.md).

#include <filesystem>

#include <opencv2/core.hpp>

namespace monoscan::cli {

struct VideoModuleApi;

/// Where the video module is looked for: monoscan_video.so beside the running binary.
std::filesystem::path video_module_path();

class VideoReader {
  public:
    /// Opens `file` (FFmpeg, then OpenCV's MJPEG reader). Throws monoscan::Error naming the file
    /// when no backend can read it, or naming the module when it cannot be loaded.
    explicit VideoReader(const std::filesystem::path& file);
    ~VideoReader();
    VideoReader(const VideoReader&) = delete;
    VideoReader& operator=(const VideoReader&) = delete;

    double fps() const;             ///< 0 when the container does not say
    double frame_count() const;     ///< an estimate, 0 when unknown
    bool grab();                    ///< the next frame; false at the end
    bool retrieve(cv::Mat& frame);  ///< decodes the grabbed frame

  private:
    const VideoModuleApi* api_ = nullptr;
    void* video_ = nullptr;
};

}  // namespace monoscan::cli
