// monoscan's video module: OpenCV's videoio behind the VideoModuleApi table (video_module.hpp).
// FFmpeg reads nearly every container and codec; OpenCV's own MJPEG reader is the fallback
// where FFmpeg is missing. The backends' log lines are silenced: a file that cannot be read
// gives the caller's one-line error, not a page of backend messages.
#include "video_module.hpp"

#include <opencv2/core/utils/logger.hpp>
#include <opencv2/videoio.hpp>

namespace {

cv::VideoCapture* as_capture(void* video) { return static_cast<cv::VideoCapture*>(video); }

void* open_video(const char* path) {
    const auto level = cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
    auto* video = new cv::VideoCapture();
    for (const int api : {cv::CAP_FFMPEG, cv::CAP_OPENCV_MJPEG}) {
        try {
            if (video->open(path, api)) break;
        } catch (const cv::Exception&) {  // a backend that rejects the file by throwing
        }
    }
    cv::utils::logging::setLogLevel(level);
    if (!video->isOpened()) {
        delete video;
        return nullptr;
    }
    return video;
}

double video_fps(void* video) { return as_capture(video)->get(cv::CAP_PROP_FPS); }
double video_frame_count(void* video) { return as_capture(video)->get(cv::CAP_PROP_FRAME_COUNT); }

bool grab_frame(void* video) {
    try {
        return as_capture(video)->grab();
    } catch (const cv::Exception&) {
        return false;
    }
}

bool retrieve_frame(void* video, cv::Mat* frame) {
    try {
        return as_capture(video)->retrieve(*frame);
    } catch (const cv::Exception&) {
        return false;
    }
}

void close_video(void* video) { delete as_capture(video); }

}  // namespace

extern "C" const monoscan::cli::VideoModuleApi* monoscan_video_api() {
    static const monoscan::cli::VideoModuleApi api = [] {
        monoscan::cli::VideoModuleApi a;
        a.open = open_video;
        a.fps = video_fps;
        a.frame_count = video_frame_count;
        a.grab = grab_frame;
        a.retrieve = retrieve_frame;
        a.close = close_video;
        return a;
    }();
    return &api;
}
