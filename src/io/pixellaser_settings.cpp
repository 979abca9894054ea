#include "io/pixellaser_settings.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "core/error.hpp"
#include "io/text.hpp"

namespace monoscan::io {
using pipeline::PixelLaserModel;

namespace {

using M = PixelLaserModel;
using R = SettingRole;

SettingFlag flag(const char* name, int position, const char* help) {
    return SettingFlag{name, help, position};
}
SettingFlag flag(const char* name, int position, FlagCheck check, double lo, double hi,
                 const char* help) {
    SettingFlag f{name, help, position};
    f.check = check;
    f.lo = lo;
    f.hi = hi;
    return f;
}
SettingFlag one_of(const char* name, int position, const char* values, const char* help) {
    SettingFlag f{name, help, position};
    f.check = FlagCheck::one_of;
    f.one_of = values;
    return f;
}
SettingFlag switch_flag(const char* name, int position, const char* help) {
    SettingFlag f{name, help, position};
    f.is_switch = true;
    return f;
}

constexpr double kNoLimit = HUGE_VAL;

// The train flags' help texts are the CLI contract (docs/cli.md): changed only with it.
const std::vector<SettingField>& build() {
    static const std::vector<SettingField> fields = {
        {"image_width", R::learned, +[](M& m) -> int& { return m.image_width; }, {}},
        {"image_height", R::learned, +[](M& m) -> int& { return m.image_height; }, {}},
        {"patches_per_group",
         R::knob,
         +[](M& m) -> int& { return m.config.patches_per_group; },
         {}},
        {"augment_gain", R::knob, +[](M& m) -> double& { return m.config.augment_gain; },
         flag("--augment-gain", 2, FlagCheck::in_range, 1.0, 4.0,
              "also train on copies of each frame with its pixel values scaled by G^-1, "
              "G^-1/2, G^1/2 and G, so the classifier has seen floor and obstacles brighter "
              "and darker, as auto-exposure and shadows make them (1 = off, as the paper)")},
        {"augment_keep_noise", R::knob, +[](M& m) -> bool& { return m.config.augment_keep_noise; },
         flag("--augment-keep-noise", 3,
              "the darker copies keep the frame's pixel noise, as a frame taken darker does "
              "(false: it is scaled down with the pixel values)")},
        {"lightmap_strength", R::knob, +[](M& m) -> double& { return m.config.lightmap_strength; },
         flag("--lightmap", 4, FlagCheck::in_range, 0.0, 1.0,
              "illumination normalisation before the features, training and scanning: "
              "each pixel divided by its neighbourhood's light (the grey frame blurred, "
              "sigma 25 px) to this power, so a shadowed floor keeps its colour and "
              "texture (0 = off, as the paper; 1 = full)")},
        {"superpixels.region_size_px", R::knob,
         +[](M& m) -> int& { return m.config.superpixels.region_size_px; },
         flag("--superpixels", 5, FlagCheck::in_range, 0, 200,
              "after the search, SLICO superpixels of about this size (px) each take the "
              "decision of most searched columns through them, and a column's boundary "
              "follows their borders (0 = off, as the paper; docs/real-rooms.md)")},
        {"superpixels.iterations",
         R::knob,
         +[](M& m) -> int& { return m.config.superpixels.iterations; },
         {}},
        {"superpixels.min_columns",
         R::knob,
         +[](M& m) -> int& { return m.config.superpixels.min_columns; },
         {}},
        {"superpixels.agreement",
         R::knob,
         +[](M& m) -> double& { return m.config.superpixels.agreement; },
         {}},
        {"superpixels.min_move_px",
         R::knob,
         +[](M& m) -> int& { return m.config.superpixels.min_move_px; },
         {}},
        {"features.hsv_smoothing", R::knob,
         +[](M& m) -> int& { return m.config.features.hsv_smoothing; },
         one_of("--hsv-smoothing", 1, "1,3,5",
                "binomial kernel size that smooths the frame before hue, saturation and value "
                "(1 = per pixel, as the paper; 3; 5 takes most pixel noise out of them)")},
        {"knn.neighbors", R::knob, +[](M& m) -> int& { return m.config.knn.neighbors; },
         flag("--neighbors", 6, FlagCheck::in_range, 1, 128, "nearest neighbours per class")},
        {"knn.threshold", R::knob, +[](M& m) -> double& { return m.config.knn.threshold; },
         flag("--threshold", 7, FlagCheck::greater_than, 0, kNoLimit,
              "score below this = obstacle")},
        {"knn.standardize", R::knob, +[](M& m) -> bool& { return m.config.knn.standardize; }, {}},
        {"search.patch_size",
         R::knob,
         +[](M& m) -> int& { return m.config.search.patch_size; },
         {}},
        {"search.columns", R::scan, +[](M& m) -> int& { return m.config.search.columns; }, {}},
        {"search.row_step_px",
         R::knob,
         +[](M& m) -> int& { return m.config.search.row_step_px; },
         {}},
        {"search.coarse_step_px",
         R::knob,
         +[](M& m) -> int& { return m.config.search.coarse_step_px; },
         {}},
        {"search.snap_to_edge",
         R::knob,
         +[](M& m) -> bool& { return m.config.search.snap_to_edge; },
         {}},
        {"search.snap_radius_px", R::knob,
         +[](M& m) -> int& { return m.config.search.snap_radius_px; },
         flag("--snap-radius", 9, FlagCheck::at_least, 0, kNoLimit,
              "pixels up or down a boundary may move to the strongest edge (PixelLaser "
              "3.2; 0 = stay at the classifier's row)")},
        {"search.snap_min_gradient",
         R::knob,
         +[](M& m) -> double& { return m.config.search.snap_min_gradient; },
         {}},
        {"search.snap_edge", R::knob,
         +[](M& m) -> segment::SnapEdge& { return m.config.search.snap_edge; },
         one_of("--snap-edge", 10, "colour,grey",
                "what the snap looks for: colour (the root mean square of the B, G and R "
                "changes, so it also finds a beige wall's foot on a grey carpet of the same "
                "brightness) or grey (the paper's intensity edge)")},
        {"search.coarse_grid_px",
         R::knob,
         +[](M& m) -> int& { return m.config.search.coarse_grid_px; },
         {}},
        {"search.fine_margin_px",
         R::knob,
         +[](M& m) -> int& { return m.config.search.fine_margin_px; },
         {}},
        {"search.top_row", R::knob, +[](M& m) -> int& { return m.config.search.top_row; }, {}},
        {"search.confirm_patches", R::knob,
         +[](M& m) -> int& { return m.config.search.confirm_patches; },
         flag("--confirm", 8, FlagCheck::at_least, 1, kNoLimit,
              "untraversable patches in a row that end a column's search (1 = the paper's "
              "first one; 2 ignores a lone misclassified floor patch)")},
        {"search.raw_offset_px",
         R::learned,
         +[](M& m) -> double& { return m.config.search.raw_offset_px; },
         {}},
        {"search.thin_min_contrast", R::knob,
         +[](M& m) -> double& { return m.config.search.thin_min_contrast; },
         flag("--thin-contrast", 11, FlagCheck::at_least, 0, kNoLimit,
              "a patch is also an obstacle when a vertical bar at most 8 px wide runs "
              "through its middle column, every column of it at least this many grey "
              "levels above or below the 3 columns on each side (a chair leg too thin to "
              "change the patch's features; 0 = off, as the paper)")},
        {"search.thin_max_width_px",
         R::knob,
         +[](M& m) -> int& { return m.config.search.thin_max_width_px; },
         {}},
        {"search.side_min_contrast", R::knob,
         +[](M& m) -> double& { return m.config.search.side_min_contrast; },
         flag("--side-contrast", 12, FlagCheck::at_least, 0, kNoLimit,
              "a patch called obstacle still counts as floor when its strongest vertical "
              "edge (at least this many levels per pixel of colour contrast) lies more "
              "than 2 px beside its middle column and the patch moved to the middle "
              "column's side of the nearest such edge on that side is clearly floor, "
              "scoring at least twice the threshold (a beam passing beside a leg or a "
              "box; 0 = off, as the paper)")},
        {"search.floor_reference_rows", R::knob,
         +[](M& m) -> int& { return m.config.search.floor_reference_rows; },
         flag("--floor-rows", 15, FlagCheck::in_range, 0,
              segment::ColumnSearchConfig::kMaxReferenceRows,
              "the patches of this many patch rows at the bottom of each scanned frame "
              "join the floor samples for that frame (the floor in front of the robot, in "
              "this frame's light; a confident obstacle there is left out, and at most a "
              "tenth of the training floor samples' count join; 0 = off, as the paper)")},
        {"search.beam_edges", R::knob, +[](M& m) -> bool& { return m.config.search.beam_edges; },
         switch_flag("--beam-edges,!--no-beam-edges", 13,
                     "a patch called floor counts as obstacle when a vertical edge strong "
                     "enough to snap to crosses it within a quarter patch of its middle column "
                     "and the patch moved to the middle column's side of that edge is obstacle "
                     "(a beam passing just inside a leg or a box; off by default, as the "
                     "paper)")},
        {"search.grow_floor_references", R::knob,
         +[](M& m) -> bool& { return m.config.search.grow_floor_references; },
         switch_flag("--grow-references,!--no-grow-references", 14,
                     "the floor patches that the coarse grid's columns passed (two steps or more "
                     "below where each stopped) join the frame's floor references, and those "
                     "columns search on from where they stopped (the floor far from the robot, "
                     "in a shadow; rays only get longer; at most half the training floor "
                     "samples' count join; off by default, as the paper)")},
        // A scan's speed approximation (the benches), never trained: in no file.
        {"search.interpolate_within_px",
         R::scan,
         +[](M& m) -> double& { return m.config.search.interpolate_within_px; },
         {}},
        {"scan.range_min_m",
         R::scan,
         +[](M& m) -> double& { return m.config.scan.range_min_m; },
         {}},
        {"scan.range_max_m",
         R::scan,
         +[](M& m) -> double& { return m.config.scan.range_max_m; },
         {}},
        {"scan.boundary_sigma_px",
         R::knob,
         +[](M& m) -> double& { return m.config.scan.boundary_sigma_px; },
         {}},
        // Training only: the learned search.raw_offset_px is what the model keeps of it.
        {"fit_raw_offset", R::training, +[](M& m) -> bool& { return m.config.fit_raw_offset; },
         switch_flag("--fit-raw-offset,!--no-fit-raw-offset", 16,
                     "with 5 or more training frames, the raw row offset may be the one whose "
                     "snapped rows fit the training frames better than the median of true - raw "
                     "rows (a sign test over the frames decides; --no-fit-raw-offset keeps the "
                     "median; on by default, beyond the paper)")},
    };
    return fields;
}

}  // namespace

const std::vector<SettingField>& pixellaser_settings() { return build(); }

const SettingField* find_pixellaser_setting(std::string_view key) {
    const auto& fields = build();
    const auto it = std::find_if(fields.begin(), fields.end(),
                                 [key](const SettingField& f) { return key == f.key; });
    return it == fields.end() ? nullptr : &*it;
}

int line_named_by(const std::string& message, const std::vector<ModelSetting>& settings) {
    int line = 0;
    for (const auto& s : settings)
        if (message.rfind(s.key + " ", 0) == 0) line = s.line;
    return line;
}

std::string SettingField::text(const PixelLaserModel& model) const {
    return std::visit(
        [&model](auto ref) -> std::string {
            // The accessors take a non-const model only to share one function per field with
            // set(); this reads.
            const auto& v = ref(const_cast<PixelLaserModel&>(model));
            using T = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<T, int>)
                return std::to_string(v);
            else if constexpr (std::is_same_v<T, double>)
                return format_number(v);
            else if constexpr (std::is_same_v<T, bool>)
                return v ? "true" : "false";
            else
                return std::string(segment::snap_edge_name(v));
        },
        ref);
}

void SettingField::set(PixelLaserModel& model, const std::string& value, const std::string& file,
                       int line) const {
    const std::string k = key;
    std::visit(
        [&](auto ref) {
            auto& v = ref(model);
            using T = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<T, int>) {
                const long long n = parse_integer(value, file, line, k);
                if (n < -2147483647LL || n > 2147483647LL)
                    throw Error(file, line, k + ": " + value + " is too large");
                v = static_cast<int>(n);
            } else if constexpr (std::is_same_v<T, double>) {
                v = parse_finite(value, file, line, k);
            } else if constexpr (std::is_same_v<T, bool>) {
                if (value != "true" && value != "false")
                    throw Error(file, line, k + ": expected true or false, got '" + value + "'");
                v = value == "true";
            } else {
                try {
                    v = segment::parse_snap_edge(value);
                } catch (const std::invalid_argument& e) {
                    throw Error(file, line, k + ": " + e.what());
                }
            }
        },
        ref);
}

std::string SettingField::range_problem(double value) const {
    if (!flag) return "";
    std::ostringstream bound;  // as train's flags say it (apps/monoscan/commands.hpp)
    bool ok = true;
    switch (flag->check) {
        case FlagCheck::none:
        case FlagCheck::one_of:  // the type's parser checks the names; hsv sizes below
            break;
        case FlagCheck::at_least:
            ok = value >= flag->lo;
            bound << ">= " << flag->lo;
            break;
        case FlagCheck::greater_than:
            ok = value > flag->lo;
            bound << "> " << flag->lo;
            break;
        case FlagCheck::in_range:
            ok = value >= flag->lo && value <= flag->hi;
            bound << "in [" << flag->lo << ", " << flag->hi << "]";
            break;
    }
    if (flag->check == FlagCheck::one_of && std::holds_alternative<IntRef>(ref)) {
        std::vector<std::string> allowed;
        std::stringstream list(flag->one_of);
        for (std::string item; std::getline(list, item, ',');) allowed.push_back(item);
        ok = std::find(allowed.begin(), allowed.end(), format_number(value)) != allowed.end();
        bound << "one of " << flag->one_of;
    }
    return ok ? "" : "must be " + bound.str() + ", got " + format_number(value);
}

}  // namespace monoscan::io
