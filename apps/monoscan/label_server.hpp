#pragma once
// The body of `monoscan label`: a web server on 127.0.0.1 (cpp-httplib) that serves the
// labelling page (io/label_page) and saves its masks (io/label_store). Every request must carry
// the random token of this run (`?token=`): another user or page of the machine that does not
// know it gets 403. Uploads larger than the largest image's mask get 413; image names that are
// not one of the images being labelled (a path, "../") get 404. With a camera file, every save
// rebuilds
// `<out>/dataset` from the labelled images (import images: ready for `monoscan train`), and
// GET /api/suggest/<image> gives a first mask to correct (label_suggestion.hpp).

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>

namespace monoscan::cli {

struct LabelOptions {
    std::string images;            ///< glob of the images to label
    std::filesystem::path out;     ///< masks/, images/ (labelled copies), dataset/
    std::filesystem::path camera;  ///< camera YAML for the dataset, or "" (masks only)
    /// PixelLaser model whose boundary is the suggestion (needs camera), or "": with a camera the
    /// flood-fill floor is suggested, without one nothing is.
    std::filesystem::path model;
    double range_max_m = 5.0;  ///< the dataset's scan limit
    int port = 0;              ///< 0 = any free port
};

/// Serves until a POST /api/quit (the page's or a script's) or the process ends. `on_listen`
/// gets the URL (with the token) once the port is bound. Throws monoscan::Error on bad input
/// (no image, an unreadable one, a port that cannot be bound).
void serve_labels(const LabelOptions& options, bool quiet,
                  const std::function<void(const std::string& url)>& on_listen);

}  // namespace monoscan::cli
