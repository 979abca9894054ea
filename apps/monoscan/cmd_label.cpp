// `monoscan label`: paint floor / obstacle / unknown masks of your own images in the browser,
// served from this machine only (127.0.0.1, a random token in the URL), and with a camera file
// get a dataset ready for `monoscan train`.

#include <iostream>
#include <memory>

#include "commands.hpp"
#include "label_server.hpp"

namespace monoscan::cli {

void register_label(CLI::App& app, const GlobalOptions& global) {
    auto* cmd = app.add_subcommand("label",
                                   "label images in the browser (brush, fill, suggest, undo, "
                                   "zoom): masks 255 floor / 0 obstacle / "
                                   "128 unknown, and with --camera a dataset for train");
    auto o = std::make_shared<LabelOptions>();
    cmd->add_option("--images", o->images, "images to label (a glob, quoted: 'dir/*.jpg')")
        ->required();
    cmd->add_option("--out", o->out,
                    "folder: masks/<stem>.png; with --camera also images/ and dataset/")
        ->required();
    cmd->add_option("--camera", o->camera,
                    "camera YAML (intrinsics and mounting): every save rebuilds <out>/dataset "
                    "from the labelled images");
    cmd->add_option("--model", o->model,
                    "PixelLaser model: its boundary is the suggested mask (needs --camera; "
                    "without --model the flood-fill floor is suggested)");
    cmd->add_option("--range-max", o->range_max_m, "the dataset's range_max (metres)")
        ->capture_default_str()
        ->check(greater_than(0));
    cmd->add_option("--port", o->port, "port on 127.0.0.1 (0: any free one)")
        ->capture_default_str()
        ->check(in_range(0, 65535));
    cmd->callback([o, &global] {
        serve_labels(*o, global.quiet, [](const std::string& url) {
            std::cout << "label: open " << url << "\n"
                      << "label: stop with Ctrl+C (every saved mask is already on disk)"
                      << std::endl;
        });
    });
}

}  // namespace monoscan::cli
