#include "io/pixellaser_model.hpp"

#include <algorithm>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/text.hpp"

namespace monoscan::io {
using pipeline::PixelLaserModel;

namespace {

// ---- settings table: every field of PixelLaserConfig, by a stable key ----------------------

struct SettingField {
    const char* key;
    std::function<std::string(PixelLaserModel&)> get;
    std::function<void(PixelLaserModel&, const std::string&, const std::string&, int)> set;
};

template <typename Ref>
SettingField int_field(const char* key, Ref ref) {
    return {key, [ref](PixelLaserModel& m) { return std::to_string(ref(m)); },
            [ref, key](PixelLaserModel& m, const std::string& v, const std::string& f, int line) {
                ref(m) = static_cast<int>(parse_integer(v, f, line, key));
            }};
}
template <typename Ref>
SettingField double_field(const char* key, Ref ref) {
    return {key, [ref](PixelLaserModel& m) { return format_number(ref(m)); },
            [ref, key](PixelLaserModel& m, const std::string& v, const std::string& f, int line) {
                ref(m) = parse_finite(v, f, line, key);
            }};
}
template <typename Ref>
SettingField bool_field(const char* key, Ref ref) {
    return {key, [ref](PixelLaserModel& m) { return std::string(ref(m) ? "true" : "false"); },
            [ref, key](PixelLaserModel& m, const std::string& v, const std::string& f, int line) {
                if (v != "true" && v != "false")
                    throw Error(f, line,
                                std::string(key) + ": expected true or false, got '" + v + "'");
                ref(m) = v == "true";
            }};
}

template <typename Ref>
SettingField snap_edge_field(const char* key, Ref ref) {
    return {key, [ref](PixelLaserModel& m) { return std::string(segment::snap_edge_name(ref(m))); },
            [ref, key](PixelLaserModel& m, const std::string& v, const std::string& f, int line) {
                try {
                    ref(m) = segment::parse_snap_edge(v);
                } catch (const std::invalid_argument& e) {
                    throw Error(f, line, std::string(key) + ": " + e.what());
                }
            }};
}

const std::vector<SettingField>& setting_fields() {
    using M = PixelLaserModel;
    static const std::vector<SettingField> fields = {
        int_field("image_width", [](M& m) -> int& { return m.image_width; }),
        int_field("image_height", [](M& m) -> int& { return m.image_height; }),
        int_field("patches_per_group", [](M& m) -> int& { return m.config.patches_per_group; }),
        double_field("augment_gain", [](M& m) -> double& { return m.config.augment_gain; }),
        bool_field("augment_keep_noise", [](M& m) -> bool& { return m.config.augment_keep_noise; }),
        double_field("lightmap_strength",
                     [](M& m) -> double& { return m.config.lightmap_strength; }),
        int_field("superpixels.region_size_px",
                  [](M& m) -> int& { return m.config.superpixels.region_size_px; }),
        int_field("superpixels.iterations",
                  [](M& m) -> int& { return m.config.superpixels.iterations; }),
        int_field("superpixels.min_columns",
                  [](M& m) -> int& { return m.config.superpixels.min_columns; }),
        double_field("superpixels.agreement",
                     [](M& m) -> double& { return m.config.superpixels.agreement; }),
        int_field("superpixels.min_move_px",
                  [](M& m) -> int& { return m.config.superpixels.min_move_px; }),
        int_field("features.hsv_smoothing",
                  [](M& m) -> int& { return m.config.features.hsv_smoothing; }),
        int_field("knn.neighbors", [](M& m) -> int& { return m.config.knn.neighbors; }),
        double_field("knn.threshold", [](M& m) -> double& { return m.config.knn.threshold; }),
        bool_field("knn.standardize", [](M& m) -> bool& { return m.config.knn.standardize; }),
        int_field("search.patch_size", [](M& m) -> int& { return m.config.search.patch_size; }),
        int_field("search.columns", [](M& m) -> int& { return m.config.search.columns; }),
        int_field("search.row_step_px", [](M& m) -> int& { return m.config.search.row_step_px; }),
        int_field("search.coarse_step_px",
                  [](M& m) -> int& { return m.config.search.coarse_step_px; }),
        bool_field("search.snap_to_edge",
                   [](M& m) -> bool& { return m.config.search.snap_to_edge; }),
        int_field("search.snap_radius_px",
                  [](M& m) -> int& { return m.config.search.snap_radius_px; }),
        double_field("search.snap_min_gradient",
                     [](M& m) -> double& { return m.config.search.snap_min_gradient; }),
        snap_edge_field("search.snap_edge",
                        [](M& m) -> segment::SnapEdge& { return m.config.search.snap_edge; }),
        int_field("search.coarse_grid_px",
                  [](M& m) -> int& { return m.config.search.coarse_grid_px; }),
        int_field("search.fine_margin_px",
                  [](M& m) -> int& { return m.config.search.fine_margin_px; }),
        int_field("search.top_row", [](M& m) -> int& { return m.config.search.top_row; }),
        int_field("search.confirm_patches",
                  [](M& m) -> int& { return m.config.search.confirm_patches; }),
        double_field("search.raw_offset_px",
                     [](M& m) -> double& { return m.config.search.raw_offset_px; }),
        double_field("search.thin_min_contrast",
                     [](M& m) -> double& { return m.config.search.thin_min_contrast; }),
        int_field("search.thin_max_width_px",
                  [](M& m) -> int& { return m.config.search.thin_max_width_px; }),
        double_field("search.side_min_contrast",
                     [](M& m) -> double& { return m.config.search.side_min_contrast; }),
        int_field("search.floor_reference_rows",
                  [](M& m) -> int& { return m.config.search.floor_reference_rows; }),
        bool_field("search.beam_edges", [](M& m) -> bool& { return m.config.search.beam_edges; }),
        bool_field("search.grow_floor_references",
                   [](M& m) -> bool& { return m.config.search.grow_floor_references; }),
        double_field("scan.range_min_m", [](M& m) -> double& { return m.config.scan.range_min_m; }),
        double_field("scan.range_max_m", [](M& m) -> double& { return m.config.scan.range_max_m; }),
        double_field("scan.boundary_sigma_px",
                     [](M& m) -> double& { return m.config.scan.boundary_sigma_px; }),
    };
    return fields;
}

// A scan's options, not the model's: the beam count and range limits come with each scan
// (the dataset's range limits, --columns), so a version 2 file does not hold them.
bool is_scan_option(const std::string& key) {
    return key == "search.columns" || key == "scan.range_min_m" || key == "scan.range_max_m";
}

// Settings added to version 2 after its first files were written: a file without one means
// what the code did before it existed (each is off by default, so the field keeps it).
bool added_in_version_2(const std::string& key) {
    return key == "lightmap_strength" || key.rfind("superpixels.", 0) == 0;
}

// Version 1 files omit the settings added after they were written; each is what the code did
// before the setting existed.
void migrate_version_1(PixelLaserModel& m) {
    m.config.features.hsv_smoothing = 1;                  // HSV of the unsmoothed frame
    m.config.search.snap_edge = segment::SnapEdge::grey;  // snapped to grey-level edges
    m.config.augment_keep_noise = false;       // darker copies' noise scaled down with the values
    m.config.search.floor_reference_rows = 0;  // searched without floor references
    m.config.search.beam_edges = false;        // ... and without beam edges
    // The other rules beyond the paper, off, whatever today's defaults are.
    m.config.search.thin_min_contrast = 0.0;
    m.config.search.side_min_contrast = 0.0;
    m.config.search.grow_floor_references = false;
    m.config.augment_gain = 1.0;
}

}  // namespace

ModelFile to_model_file(const PixelLaserModel& model, const std::string& dataset,
                        const std::string& frames, int frame_count) {
    model.validate();
    ModelFile f;
    f.method = "knn";
    for (const auto feature : model.config.features.features)
        f.features.emplace_back(features::feature_name(feature));
    PixelLaserModel copy = model;
    for (const auto& field : setting_fields())
        if (!is_scan_option(field.key)) f.settings.push_back({field.key, field.get(copy), 0});
    // Record the standardisation the classifier will use, so the file states it exactly.
    const classify::Standardization st =
        model.standardization ? *model.standardization
        : model.config.knn.standardize
            ? classify::Standardization::fit(model.traversable, model.untraversable, model.dims)
            : classify::Standardization::identity(model.dims);
    f.standardization_mean = st.mean;
    f.standardization_scale = st.scale;
    f.training_dataset = dataset;
    f.training_frames = frames;
    f.training_frame_count = frame_count;
    f.traversable = model.traversable;
    f.obstacle = model.untraversable;
    return f;
}

PixelLaserModel from_model_file(const ModelFile& file, const std::filesystem::path& path) {
    const std::string p = path.string();
    if (file.method != "knn")
        throw Error(p, 0, "method '" + file.method + "' is not supported (knn)");
    PixelLaserModel m;
    m.config.features.features.clear();
    for (const auto& name : file.features) {
        try {
            m.config.features.features.push_back(features::parse_feature(name));
        } catch (const std::invalid_argument& e) {
            throw Error(p, 0, std::string("features: ") + e.what());
        }
    }
    if (file.version == 1) migrate_version_1(m);
    const auto& fields = setting_fields();
    std::vector<bool> given(fields.size(), false);
    for (const auto& s : file.settings) {
        const auto it = std::find_if(fields.begin(), fields.end(),
                                     [&](const SettingField& f) { return s.key == f.key; });
        if (it == fields.end() || (file.version >= 2 && is_scan_option(s.key)))
            throw Error(p, s.line,
                        "unknown setting '" + s.key + "'" +
                            (it == fields.end() ? "" : " (a scan's option: the dataset gives it)"));
        it->set(m, s.value, p, s.line);
        given[static_cast<std::size_t>(it - fields.begin())] = true;
    }
    if (file.version >= 2)  // a version 2 file states every setting: nothing is assumed
        for (std::size_t i = 0; i < fields.size(); ++i)
            if (!given[i] && !is_scan_option(fields[i].key) && !added_in_version_2(fields[i].key))
                throw Error(p, file.settings.empty() ? 0 : file.settings.front().line - 1,
                            std::string("settings: '") + fields[i].key + "' is missing");
    m.dims = static_cast<int>(file.dims());
    m.traversable = file.traversable;
    m.untraversable = file.obstacle;
    m.standardization =
        classify::Standardization{file.standardization_mean, file.standardization_scale};
    try {
        m.config.validate();
        m.validate();
    } catch (const std::invalid_argument& e) {
        // The settings' checks name the setting ("knn.threshold must be ..."): point at its line.
        const std::string what = e.what();
        int line = 0;
        for (const auto& s : file.settings)
            if (what.rfind(s.key + " ", 0) == 0) line = s.line;
        throw Error(p, line, what);
    }
    return m;
}

PixelLaserModel load_pixellaser_model(const std::filesystem::path& path) {
    return from_model_file(read_model_file(path), path);
}

}  // namespace monoscan::io
