#include "label_server.hpp"

#include <algorithm>
#include <cstdint>
#include <iomanip>
#include <iostream>
#include <memory>
#include <mutex>
#include <random>
#include <span>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "commands.hpp"
#include "core/error.hpp"
#include "core/mask.hpp"
#include "importers.hpp"
#include "io/label_page.hpp"
#include "io/label_store.hpp"
#include "label_suggestion.hpp"

// Last: httplib.h's system headers break Eigen's templates when they come first.
#include <httplib.h>

namespace monoscan::cli {
namespace {

namespace fs = std::filesystem;

// 128 random bits as hex: the URL the command prints is the only way in.
std::string random_token() {
    std::random_device rd;
    std::ostringstream s;
    for (int i = 0; i < 4; ++i) s << std::hex << std::setw(8) << std::setfill('0') << rd();
    return s.str();
}

bool equal_tokens(const std::string& a, const std::string& b) {
    if (a.size() != b.size()) return false;
    unsigned diff = 0;  // no early exit: the time does not tell how much of a guess was right
    for (std::size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned>(a[i] ^ b[i]);
    return diff == 0;
}

void text(httplib::Response& res, int status, const std::string& body) {
    res.status = status;
    res.set_content(body + "\n", "text/plain");
}

// The labelled images and their masks as a dataset (import images: frames, masks, truth).
void rebuild_dataset(const LabelOptions& o, const io::LabelStore& store) {
    if (o.camera.empty()) return;
    fs::create_directories(o.out / "images");
    for (const auto& im : store.images())
        if (store.labelled(im))
            fs::copy_file(im.path, o.out / "images" / im.name,
                          fs::copy_options::overwrite_existing);
    ImagesImportOptions io_opts;
    io_opts.images = (o.out / "images" / "*").string();
    io_opts.masks = (o.out / "masks" / "*.png").string();
    io_opts.camera = o.camera;
    io_opts.out = o.out / "dataset";
    io_opts.range_max_m = o.range_max_m;
    import_images(io_opts, true);
}

}  // namespace

void serve_labels(const LabelOptions& o, bool quiet,
                  const std::function<void(const std::string& url)>& on_listen) {
    if (!o.model.empty() && o.camera.empty())
        throw UsageError("--model needs --camera (the model scans with the camera's geometry)");
    const io::LabelStore store(expand_glob(o.images), o.out);
    const std::string token = random_token();
    std::size_t max_pixels = 0;
    for (const auto& im : store.images())
        max_pixels = std::max(max_pixels, static_cast<std::size_t>(im.width) * im.height);
    std::mutex saving;                          // one save (mask + dataset) at a time
    std::unique_ptr<LabelSuggester> suggester;  // checked before the server starts
    if (!o.camera.empty()) suggester = std::make_unique<LabelSuggester>(o.camera, o.model);

    httplib::Server server;
    server.set_payload_max_length(max_pixels + 1024);
    server.set_pre_routing_handler([&](const httplib::Request& req, httplib::Response& res) {
        if (!equal_tokens(req.get_param_value("token"), token)) {
            text(res, 403, "missing or wrong token: open the URL monoscan label printed");
            return httplib::Server::HandlerResponse::Handled;
        }
        return httplib::Server::HandlerResponse::Unhandled;
    });
    server.Get("/", [&](const httplib::Request&, httplib::Response& res) {
        res.set_header("Cache-Control", "no-store");
        res.set_content(io::label_page_html(token), "text/html; charset=utf-8");
    });
    server.Get("/api/images", [&](const httplib::Request&, httplib::Response& res) {
        nlohmann::json list = nlohmann::json::array();
        for (const auto& im : store.images())
            list.push_back({{"name", im.name},
                            {"width", im.width},
                            {"height", im.height},
                            {"labelled", store.labelled(im)}});
        res.set_content(list.dump(), "application/json");
    });
    server.Get(R"(/api/image/(.+))", [&](const httplib::Request& req, httplib::Response& res) {
        const io::LabelImage* im = store.find(req.matches[1].str());
        if (!im) return text(res, 404, "not one of the images being labelled");
        const auto png = store.image_png(*im);
        res.set_content(std::string(png.begin(), png.end()), "image/png");
    });
    server.Get(R"(/api/mask/(.+))", [&](const httplib::Request& req, httplib::Response& res) {
        const io::LabelImage* im = store.find(req.matches[1].str());
        if (!im) return text(res, 404, "not one of the images being labelled");
        const auto bytes = store.mask_bytes(*im);
        if (!bytes) {  // not an error: the page starts from "unknown"
            res.status = 204;
            return;
        }
        res.set_content(std::string(bytes->begin(), bytes->end()), "application/octet-stream");
    });
    server.Get(R"(/api/suggest/(.+))", [&](const httplib::Request& req, httplib::Response& res) {
        const io::LabelImage* im = store.find(req.matches[1].str());
        if (!im) return text(res, 404, "not one of the images being labelled");
        if (!suggester) return text(res, 404, "no suggestion: start label with --camera");
        const cv::Mat bgr = cv::imread(im->path.string(), cv::IMREAD_COLOR);
        if (bgr.empty()) return text(res, 500, im->path.string() + ": cannot read the image");
        try {
            const Mask mask = suggester->suggest(bgr);
            res.set_header("X-Suggestion", suggester->method());
            res.set_content(std::string(mask.data.begin(), mask.data.end()),
                            "application/octet-stream");
        } catch (const std::invalid_argument& e) {
            return text(res, 409, im->name + ": " + e.what());
        }
    });
    server.Put(R"(/api/mask/(.+))", [&](const httplib::Request& req, httplib::Response& res) {
        const io::LabelImage* im = store.find(req.matches[1].str());
        if (!im) return text(res, 404, "not one of the images being labelled");
        // The body is whole here (httplib reads it before calling us): a browser closed in the
        // middle of a save never gets this far, and the write itself is atomic.
        const std::lock_guard lock(saving);
        try {
            const std::span bytes(reinterpret_cast<const std::uint8_t*>(req.body.data()),
                                  req.body.size());
            store.save_mask(*im, bytes);
            rebuild_dataset(o, store);
        } catch (const std::invalid_argument& e) {
            return text(res, 400, e.what());
        } catch (const std::exception& e) {
            return text(res, 500, e.what());
        }
        if (!quiet) std::cerr << "label: saved " << store.mask_path(*im).string() << "\n";
        text(res, 200, store.mask_path(*im).filename().string());
    });
    server.Post("/api/quit", [&](const httplib::Request&, httplib::Response& res) {
        text(res, 200, "bye");
        server.stop();
    });

    const int port = o.port > 0 ? (server.bind_to_port("127.0.0.1", o.port) ? o.port : -1)
                                : server.bind_to_any_port("127.0.0.1");
    if (port < 0) throw Error("--port " + std::to_string(o.port) + ": cannot listen on it");
    on_listen("http://127.0.0.1:" + std::to_string(port) + "/?token=" + token);
    server.listen_after_bind();
}

}  // namespace monoscan::cli
