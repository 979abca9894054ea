// `monoscan train`: train a traversability classifier from labelled frames (PixelLaser 2.1-2.3)

#include <iostream>
#include <memory>

#include "commands.hpp"
#include "pixellaser_jobs.hpp"

namespace monoscan::cli {

void register_train(CLI::App& app, const GlobalOptions& global) {
    auto* cmd = app.add_subcommand(
        "train", "train a traversability classifier from labelled frames (PixelLaser 2.1-2.3)");
    auto o = std::make_shared<TrainOptions>();
    cmd->add_option("--dataset", o->dataset, "dataset folder (frames with masks or truth)")
        ->required();
    cmd->add_option("--frames", o->frames, "frames A:B to train on (default: all)");
    cmd->add_option("--method", o->method, "classifier: knn (PixelLaser's kNN ratio)")
        ->capture_default_str();
    cmd->add_option("--out", o->out, "model file to write (YAML)")->required();
    cmd->add_option("--features", o->features,
                    "feature set: 'paper' or comma-separated names (see 'monoscan features')")
        ->capture_default_str();
    add_hsv_smoothing_option(cmd, o->hsv_smoothing);
    cmd->add_option("--augment-gain", o->augment_gain,
                    "also train on copies of each frame with its pixel values scaled by G^-1, "
                    "G^-1/2, G^1/2 and G, so the classifier has seen floor and obstacles brighter "
                    "and darker, as auto-exposure and shadows make them (1 = off, as the paper)")
        ->capture_default_str()
        ->check(in_range(1.0, 4.0));
    cmd->add_option("--augment-keep-noise", o->augment_keep_noise,
                    "the darker copies keep the frame's pixel noise, as a frame taken darker does "
                    "(false: it is scaled down with the pixel values)")
        ->default_str(o->augment_keep_noise ? "true" : "false");
    cmd->add_option("--neighbors", o->neighbors, "nearest neighbours per class")
        ->capture_default_str()
        ->check(in_range(1, 128));
    cmd->add_option("--threshold", o->threshold, "score below this = obstacle")
        ->capture_default_str()
        ->check(greater_than(0));
    cmd->add_option("--confirm", o->confirm_patches,
                    "untraversable patches in a row that end a column's search (1 = the paper's "
                    "first one; 2 ignores a lone misclassified floor patch)")
        ->capture_default_str()
        ->check(at_least(1));
    cmd->add_option("--snap-radius", o->snap_radius_px,
                    "pixels up or down a boundary may move to the strongest edge (PixelLaser "
                    "3.2; 0 = stay at the classifier's row)")
        ->capture_default_str()
        ->check(at_least(0));
    cmd->add_option("--snap-edge", o->snap_edge,
                    "what the snap looks for: colour (the root mean square of the B, G and R "
                    "changes, so it also finds a beige wall's foot on a grey carpet of the same "
                    "brightness) or grey (the paper's intensity edge)")
        ->capture_default_str()
        ->check(CLI::IsMember({"colour", "grey"}));
    cmd->add_option("--thin-contrast", o->thin_contrast,
                    "a patch is also an obstacle when a vertical bar at most 8 px wide runs "
                    "through its middle column, every column of it at least this many grey "
                    "levels above or below the 3 columns on each side (a chair leg too thin to "
                    "change the patch's features; 0 = off, as the paper)")
        ->capture_default_str()
        ->check(at_least(0));
    cmd->add_option("--side-contrast", o->side_contrast,
                    "a patch called obstacle still counts as floor when its strongest vertical "
                    "edge (at least this many levels per pixel of colour contrast) lies more "
                    "than 2 px beside its middle column and the patch moved to the middle "
                    "column's side of the nearest such edge on that side is clearly floor, "
                    "scoring at least twice the threshold (a beam passing beside a leg or a "
                    "box; 0 = off, as the paper)")
        ->capture_default_str()
        ->check(at_least(0));
    cmd->add_flag("--beam-edges,!--no-beam-edges", o->beam_edges,
                  "a patch called floor counts as obstacle when a vertical edge strong enough to "
                  "snap to crosses it within a quarter patch of its middle column and the patch "
                  "moved to the middle column's side of that edge is obstacle (a beam passing "
                  "just inside a leg or a box; off by default, as the paper)");
    cmd->add_flag("--grow-references,!--no-grow-references", o->grow_references,
                  "the floor patches that the coarse grid's columns passed (two steps or more "
                  "below where each stopped) join the frame's floor references, and those "
                  "columns search on from where they stopped (the floor far from the robot, "
                  "in a shadow; rays only get longer; at most half the training floor samples' "
                  "count join; off by default, as the paper)");
    cmd->add_option("--floor-rows", o->floor_rows,
                    "the patches of this many patch rows at the bottom of each scanned frame "
                    "join the floor samples for that frame (the floor in front of the robot, in "
                    "this frame's light; a confident obstacle there is left out, and at most a "
                    "tenth of the training floor samples' count join; 0 = off, as the paper)")
        ->capture_default_str()
        ->check(in_range(0, segment::ColumnSearchConfig::kMaxReferenceRows));
    cmd->add_option("--seed", o->seed, "patch sampling seed")->capture_default_str();
    cmd->callback([o, &global] {
        const TrainReport r = run_train(*o, global.quiet);
        std::cout << "trained on " << r.frames << " frames: " << r.traversable << " traversable + "
                  << r.untraversable << " obstacle patches -> " << o->out.string() << " ("
                  << r.file_bytes / 1024 << " kB)\n";
    });
}

}  // namespace monoscan::cli
