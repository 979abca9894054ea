#include "io/atomic_file.hpp"

#include <unistd.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <random>

#include "core/error.hpp"

namespace monoscan::io {
namespace fs = std::filesystem;

namespace {
fs::path temporary_name(const fs::path& path) {
    static thread_local std::mt19937_64 rng{std::random_device{}()};
    const auto tag = std::to_string(getpid()) + "-" + std::to_string(rng() % 1000000007ULL);
    return path.parent_path() /
           ("." + path.stem().string() + ".tmp-" + tag + path.extension().string());
}
}  // namespace

void write_atomic_with(const fs::path& path, const std::function<void(const fs::path&)>& write) {
    std::error_code ec;
    if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
    if (ec) throw Error(path.parent_path().string(), 0, "cannot create folder: " + ec.message());
    const fs::path tmp = temporary_name(path);
    try {
        write(tmp);
        fs::rename(tmp, path, ec);
        if (ec) throw Error(path.string(), 0, "cannot rename temporary file: " + ec.message());
    } catch (...) {
        fs::remove(tmp, ec);
        throw;
    }
}

void write_file_atomic(const fs::path& path, std::string_view contents) {
    write_atomic_with(path, [&](const fs::path& tmp) {
        std::ofstream out(tmp, std::ios::binary);
        out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
        out.flush();
        if (!out) throw Error(path.string(), 0, "cannot write file");
    });
}

void write_image_atomic(const fs::path& path, const cv::Mat& image) {
    write_atomic_with(path, [&](const fs::path& tmp) {
        bool ok = false;
        try {
            ok = cv::imwrite(tmp.string(), image);
        } catch (const cv::Exception& e) {
            throw Error(path.string(), 0, std::string("cannot encode image: ") + e.what());
        }
        if (!ok) throw Error(path.string(), 0, "cannot write image");
    });
}

}  // namespace monoscan::io
