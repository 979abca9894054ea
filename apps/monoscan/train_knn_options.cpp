#include "train_knn_options.hpp"

#include "commands.hpp"

namespace monoscan::cli {

void add_train_search_options(CLI::App* cmd, TrainOptions& o) {
    cmd->add_option("--thin-contrast", o.thin_contrast,
                    "a patch is also an obstacle when a vertical bar at most 8 px wide runs "
                    "through its middle column, every column of it at least this many grey "
                    "levels above or below the 3 columns on each side (a chair leg too thin to "
                    "change the patch's features; 0 = off, as the paper)")
        ->capture_default_str()
        ->check(at_least(0));
    cmd->add_option("--side-contrast", o.side_contrast,
                    "a patch called obstacle still counts as floor when its strongest vertical "
                    "edge (at least this many levels per pixel of colour contrast) lies more "
                    "than 2 px beside its middle column and the patch moved to the middle "
                    "column's side of the nearest such edge on that side is clearly floor, "
                    "scoring at least twice the threshold (a beam passing beside a leg or a "
                    "box; 0 = off, as the paper)")
        ->capture_default_str()
        ->check(at_least(0));
    cmd->add_flag("--beam-edges,!--no-beam-edges", o.beam_edges,
                  "a patch called floor counts as obstacle when a vertical edge strong enough to "
                  "snap to crosses it within a quarter patch of its middle column and the patch "
                  "moved to the middle column's side of that edge is obstacle (a beam passing "
                  "just inside a leg or a box; off by default, as the paper)");
    cmd->add_flag("--grow-references,!--no-grow-references", o.grow_references,
                  "the floor patches that the coarse grid's columns passed (two steps or more "
                  "below where each stopped) join the frame's floor references, and those "
                  "columns search on from where they stopped (the floor far from the robot, "
                  "in a shadow; rays only get longer; at most half the training floor samples' "
                  "count join; off by default, as the paper)");
    cmd->add_option("--floor-rows", o.floor_rows,
                    "the patches of this many patch rows at the bottom of each scanned frame "
                    "join the floor samples for that frame (the floor in front of the robot, in "
                    "this frame's light; a confident obstacle there is left out, and at most a "
                    "tenth of the training floor samples' count join; 0 = off, as the paper)")
        ->capture_default_str()
        ->check(in_range(0, segment::ColumnSearchConfig::kMaxReferenceRows));
}

}  // namespace monoscan::cli
