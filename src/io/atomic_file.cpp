#include "io/atomic_file.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <string>
#include <system_error>
#include <vector>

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
// Temporary files of `path` left by runs killed with kill -9 (their process is gone): removed
// by the next write of the same file. Staging folders (hidden, made fresh by this process) are
// not scanned: they hold no leftovers, and scanning them per picture would cost O(n^2).
void remove_stale_temporaries(const fs::path& path) {
    const fs::path parent = path.parent_path().empty() ? fs::path(".") : path.parent_path();
    if (parent.filename().string().rfind('.', 0) == 0 && parent.filename() != "." &&
        parent.filename() != "..")
        return;
    const std::string prefix = "." + path.stem().string() + ".tmp-";
    std::error_code ec;
    std::vector<fs::path> stale;
    for (const auto& e : fs::directory_iterator(parent, ec)) {
        const std::string name = e.path().filename().string();
        if (name.rfind(prefix, 0) != 0) continue;
        const std::size_t dash = name.find('-', prefix.size());
        const std::string pid_text = name.substr(prefix.size(), dash - prefix.size());
        if (pid_text.empty() || pid_text.size() > 9 ||
            pid_text.find_first_not_of("0123456789") != std::string::npos)
            continue;
        const auto pid = static_cast<pid_t>(std::stol(pid_text));
        if (pid != getpid() && kill(pid, 0) != 0 && errno == ESRCH) stale.push_back(e.path());
    }
    for (const fs::path& p : stale) fs::remove(p, ec);
}
}  // namespace

void write_atomic_with(const fs::path& path, const std::function<void(const fs::path&)>& write) {
    std::error_code ec;
    if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
    if (ec) throw Error(path.parent_path().string(), 0, "cannot create folder: " + ec.message());
    remove_stale_temporaries(path);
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

AtomicFileSet::~AtomicFileSet() {
    if (committed_) return;
    std::error_code ignored;
    for (const auto& [tmp, path] : files_) fs::remove(tmp, ignored);
}

void AtomicFileSet::add(const fs::path& path, const std::function<void(const fs::path&)>& write) {
    std::error_code ec;
    if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
    if (ec) throw Error(path.parent_path().string(), 0, "cannot create folder: " + ec.message());
    remove_stale_temporaries(path);
    const fs::path tmp = temporary_name(path);
    files_.emplace_back(tmp, path);  // before writing: the destructor removes a partial file
    write(tmp);
}

void AtomicFileSet::add_text(const fs::path& path, std::string_view contents) {
    add(path, [&](const fs::path& tmp) {
        std::ofstream out(tmp, std::ios::binary);
        out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
        out.flush();
        if (!out) throw Error(path.string(), 0, "cannot write file");
    });
}

void AtomicFileSet::add_image(const fs::path& path, const cv::Mat& image) {
    add(path, [&](const fs::path& tmp) {
        bool ok = false;
        try {
            ok = cv::imwrite(tmp.string(), image);
        } catch (const cv::Exception& e) {
            throw Error(path.string(), 0, std::string("cannot encode image: ") + e.what());
        }
        if (!ok) throw Error(path.string(), 0, "cannot write image");
    });
}

void AtomicFileSet::commit() {
    std::error_code ec;
    for (const auto& [tmp, path] : files_) {
        fs::rename(tmp, path, ec);
        if (ec) throw Error(path.string(), 0, "cannot rename temporary file: " + ec.message());
    }
    committed_ = true;
}

}  // namespace monoscan::io
