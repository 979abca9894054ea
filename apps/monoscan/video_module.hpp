#pragma once
// The interface between monoscan and its video module (video_module.cpp, built as
// monoscan_video.so beside the binary and loaded by VideoReader on first use). One exported C
// function returns a table of functions, so the binary looks up one symbol; the table's
// version guards against a module left over from another build. Both sides are built together,
// so cv::Mat may cross it.

#include <opencv2/core.hpp>

namespace monoscan::cli {

struct VideoModuleApi {
    static constexpr int kVersion = 1;
    int version = kVersion;
    /// An open video, or nullptr when no backend can read the file (never throws).
    void* (*open)(const char* path) = nullptr;
    double (*fps)(void* video) = nullptr;          ///< 0 when the container does not say
    double (*frame_count)(void* video) = nullptr;  ///< an estimate, 0 when unknown
    bool (*grab)(void* video) = nullptr;           ///< false at the end or on a read error
    bool (*retrieve)(void* video, cv::Mat* frame) = nullptr;  ///< decodes the grabbed frame
    void (*close)(void* video) = nullptr;
};

}  // namespace monoscan::cli

/// The module's one exported symbol.
extern "C" const monoscan::cli::VideoModuleApi* monoscan_video_api();
inline constexpr const char* kVideoModuleSymbol = "monoscan_video_api";
