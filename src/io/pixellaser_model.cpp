#include "io/pixellaser_model.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/pixellaser_settings.hpp"

namespace monoscan::io {
using pipeline::PixelLaserModel;

namespace {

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
    for (const auto& field : pixellaser_settings())
        if (field.in_model_file()) f.settings.push_back({field.key, field.text(model), 0});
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
    const auto& fields = pixellaser_settings();
    std::vector<bool> given(fields.size(), false);
    for (const auto& s : file.settings) {
        const SettingField* field = find_pixellaser_setting(s.key);
        // Version 1 files also held a scan's options (read, then overwritten by each scan).
        const bool legacy_scan_option =
            field != nullptr && file.version == 1 && field->role == SettingRole::scan;
        if (field == nullptr || (!field->in_model_file() && !legacy_scan_option))
            throw Error(p, s.line,
                        "unknown setting '" + s.key + "'" +
                            (field == nullptr ? ""
                             : field->role == SettingRole::scan
                                 ? " (a scan's option: the dataset gives it)"
                                 : " (a training option: the model holds what it learned)"));
        field->set(m, s.value, p, s.line);
        given[static_cast<std::size_t>(field - fields.data())] = true;
    }
    if (file.version >= 2)  // a version 2 file states every setting: nothing is assumed
        for (std::size_t i = 0; i < fields.size(); ++i)
            if (!given[i] && fields[i].in_model_file() && !added_in_version_2(fields[i].key))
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
        throw Error(p, line_named_by(e.what(), file.settings), e.what());  // the setting's line
    }
    return m;
}

PixelLaserModel load_pixellaser_model(const std::filesystem::path& path) {
    return from_model_file(read_model_file(path), path);
}

}  // namespace monoscan::io
