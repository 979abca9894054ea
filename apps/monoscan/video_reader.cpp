#include "video_reader.hpp"

#include <dlfcn.h>

#include <string>
#include <system_error>

#include "core/error.hpp"
#include "video_module.hpp"

namespace monoscan::cli {
namespace fs = std::filesystem;

fs::path video_module_path() {
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    return (ec ? fs::path{} : self.parent_path()) / "monoscan_video.so";
}

namespace {

// Opens the module and returns its table. Throws monoscan::Error naming the module's path.
const VideoModuleApi* open_module() {
    const fs::path path = video_module_path();
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        const char* why = dlerror();
        throw Error(path.string(), 0,
                    std::string("video support cannot be loaded (") + (why ? why : "unknown") +
                        "); it is built with monoscan and must stay beside the binary");
    }
    using Entry = const VideoModuleApi* (*)();
    const auto entry = reinterpret_cast<Entry>(dlsym(handle, kVideoModuleSymbol));
    const VideoModuleApi* table = entry ? entry() : nullptr;
    if (!table || table->version != VideoModuleApi::kVersion)
        throw Error(path.string(), 0, "is not the video module of this monoscan build");
    return table;
}

// Loaded once and kept (unloading FFmpeg and GStreamer at exit gains nothing); a load that
// throws is tried again at the next call.
const VideoModuleApi* load_module() {
    static const VideoModuleApi* const api = open_module();
    return api;
}

}  // namespace

VideoReader::VideoReader(const fs::path& file) : api_(load_module()) {
    video_ = api_->open(file.c_str());
    if (!video_)
        throw Error(file.string(), 0, "cannot be read as a video (tried FFmpeg and MJPEG)");
}

VideoReader::~VideoReader() { api_->close(video_); }

double VideoReader::fps() const { return api_->fps(video_); }
double VideoReader::frame_count() const { return api_->frame_count(video_); }
bool VideoReader::grab() { return api_->grab(video_); }
bool VideoReader::retrieve(cv::Mat& frame) { return api_->retrieve(video_, &frame); }

}  // namespace monoscan::cli
