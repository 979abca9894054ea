// `monoscan features`: PixelLaser 2.2's feature study on a labelled dataset, and the search
// settings that go with the set it suggests

#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "features/feature_set.hpp"
#include "jobs.hpp"
#include "segment/column_search.hpp"

namespace monoscan::cli {

void register_features(CLI::App& app, const GlobalOptions& global) {
    auto* cmd = app.add_subcommand(
        "features",
        "ROC AUC and patch accuracy of each feature alone and in pairs (PixelLaser 2.2); "
        "suggests a set, a stopping rule (thin bars and side edges included) and a snap radius "
        "for train");
    auto o = std::make_shared<FeatureStudyOptions>();
    cmd->add_option("--dataset", o->dataset, "dataset folder with masks or truth")->required();
    cmd->add_option("--frames", o->frames, "training frames A:B (default: first half)");
    cmd->add_option("--test-frames", o->test_frames,
                    "test frames A:B (default: the frames after the training frames)");
    cmd->add_option("--features", o->features,
                    "choose the search settings for this set ('paper' or comma-separated names) "
                    "instead of the one the study suggests");
    add_hsv_smoothing_option(cmd, o->hsv_smoothing);
    cmd->add_option("--augment-gain", o->augment_gain,
                    "also run the study with this brightness augmentation (train --augment-gain) "
                    "and keep it where its best search setting does better (1 = never)")
        ->capture_default_str()
        ->check(in_range(1.0, 4.0));
    cmd->add_option("--lightmap", o->lightmap_strength,
                    "also run the study on the frames with illumination normalisation of this "
                    "strength (train --lightmap) and keep it where its best search setting does "
                    "better (0 = never, the default)")
        ->capture_default_str()
        ->check(in_range(0.0, 1.0));
    cmd->add_option("--floor-rows", o->floor_rows,
                    "the suggestion passes this to train --floor-rows: the patch rows at the "
                    "bottom of each scanned frame that join its floor samples (0 = none, as the "
                    "paper; the study's own searches run without them)")
        ->capture_default_str()
        ->check(in_range(0, segment::ColumnSearchConfig::kMaxReferenceRows));
    cmd->add_flag("--beam-edges,!--no-beam-edges", o->beam_edges,
                  "whether the suggestion passes train --beam-edges (on by default; the study's "
                  "own searches run without them)");
    cmd->add_flag("--grow-references,!--no-grow-references", o->grow_references,
                  "whether the suggestion passes train --grow-references (on by default; the "
                  "study's own searches run without them)");
    cmd->add_option("--seed", o->seed, "patch sampling seed")->capture_default_str();
    auto hs_hist = std::make_shared<std::string>("no");
    cmd->add_option("--hs-hist", *hs_hist,
                    "the hue-saturation histogram's bins (hs_hist_*, Maier et al.): 'no' (the "
                    "default), 'choose' (in the pool the study chooses from) or 'always' (added "
                    "to every set it tries); train --features auto,hs_hist or auto+hs_hist")
        ->capture_default_str()
        ->check(CLI::IsMember({"no", "choose", "always"}));
    cmd->callback([o, hs_hist, &global] {
        if (*hs_hist != "no") {
            const auto& bins = features::hs_histogram_features();
            o->pool.extra.assign(bins.begin(), bins.end());
            o->pool.always = *hs_hist == "always";
        }
        print_feature_study(std::cout, run_feature_study(*o, global.quiet));
    });
}

}  // namespace monoscan::cli
