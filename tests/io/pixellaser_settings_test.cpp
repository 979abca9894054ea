// The settings table (io/pixellaser_settings.hpp): it covers every field of the PixelLaser
// config, each row is its own field and round-trips through the model file and a train config
// file, and train config files with bad content are refused naming the file, line and key.
#include <unistd.h>
#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "io/model_file.hpp"
#include "io/pixellaser_model.hpp"
#include "io/pixellaser_settings.hpp"
#include "io/text.hpp"
#include "io/train_config.hpp"
#include "io_test_util.hpp"

namespace monoscan::io {
namespace {
namespace fs = std::filesystem;
using pipeline::PixelLaserModel;
using testing::write_text;

// ---- fields of an aggregate, counted (C++20): the most initialisers T{...} takes -------------
struct AnyField {
    template <typename T>
    operator T() const;  // unevaluated only
};
template <typename T, typename... A>
constexpr std::size_t field_count() {
    if constexpr (requires { T{A{}..., AnyField{}}; })
        return field_count<T, A..., AnyField>();
    else
        return sizeof...(A);
}

std::size_t rows_with_prefix(const std::string& prefix) {
    std::size_t n = 0;
    for (const auto& s : pixellaser_settings()) n += std::string(s.key).rfind(prefix, 0) == 0;
    return n;
}

// Fails when a field is added to a config without its row in io/pixellaser_settings.cpp (and
// so without its place in the model file, train --config and, for a knob, a flag).
TEST(PixelLaserSettings, EveryFieldOfTheConfigHasARow) {
    EXPECT_EQ(rows_with_prefix("knn."), field_count<classify::KnnConfig>());
    EXPECT_EQ(rows_with_prefix("search."), field_count<segment::ColumnSearchConfig>());
    EXPECT_EQ(rows_with_prefix("scan."), field_count<scan::ScanConfig>());
    EXPECT_EQ(rows_with_prefix("superpixels."), field_count<segment::SuperpixelVoteConfig>());
    // FeatureSet's feature list is the model file's `features`, not a setting.
    EXPECT_EQ(rows_with_prefix("features."), field_count<features::FeatureSet>() - 1);
    std::size_t top = 0;
    for (const auto& s : pixellaser_settings())
        top += std::string(s.key).find('.') == std::string::npos;
    // PixelLaserConfig: its five nested configs are counted above; the model's image size has
    // two rows and its samples, dims and standardisation are the file's own sections.
    EXPECT_EQ(top - 2, field_count<pipeline::PixelLaserConfig>() - 5);
}

PixelLaserModel settings_model() {
    PixelLaserModel m;
    m.config.features = features::FeatureSet::paper_default();
    m.dims = m.config.features.dims();
    m.traversable.assign(static_cast<std::size_t>(m.dims) * 2, 1.0f);
    m.untraversable.assign(static_cast<std::size_t>(m.dims) * 2, 2.0f);
    m.traversable[0] = 3.0f;
    m.untraversable[1] = 5.0f;
    m.image_width = 160;
    m.image_height = 120;
    return m;
}

// Another valid value of the row's field than `m` holds.
std::string changed_value(const SettingField& s, const PixelLaserModel& m) {
    const std::string v = s.text(m);
    if (std::string(s.key) == "features.hsv_smoothing") return v == "3" ? "5" : "3";
    if (std::holds_alternative<IntRef>(s.ref)) {  // one up, or one down where up is too far
        for (const int step : {1, -1}) {
            PixelLaserModel tried = m;
            s.set(tried, std::to_string(std::stoi(v) + step), "", 0);
            try {
                tried.validate();
                return std::to_string(std::stoi(v) + step);
            } catch (const std::invalid_argument&) {
            }
        }
    }
    if (std::holds_alternative<DoubleRef>(s.ref)) {
        return format_number(std::stod(v) + 0.125);
    }
    if (std::holds_alternative<BoolRef>(s.ref)) return v == "true" ? "false" : "true";
    return v == "grey" ? "colour" : "grey";
}

fs::path settings_scratch(const std::string& name) {
    return fs::temp_directory_path() / ("monoscan_settings_" + std::to_string(getpid()) + name);
}

// Each row is a field of its own: changing it through the table changes that row's text only,
// and the change survives the model file (written and read) or a train config file.
TEST(PixelLaserSettings, EachRowIsItsOwnFieldAndRoundTrips) {
    const PixelLaserModel base = settings_model();
    const fs::path model_path = settings_scratch("m.yaml"),
                   config_path = settings_scratch("c.yaml");
    int model_rows = 0, config_rows = 0;
    for (const SettingField& row : pixellaser_settings()) {
        if (!row.in_model_file() && !row.in_config_file()) continue;
        PixelLaserModel m = base;
        const std::string value = changed_value(row, base);
        row.set(m, value, "", 0);
        ASSERT_EQ(row.text(m), value) << row.key;
        for (const SettingField& other : pixellaser_settings())
            if (&other != &row) {
                EXPECT_EQ(other.text(m), other.text(base)) << row.key;
            }
        if (row.in_model_file()) {
            ++model_rows;
            write_model_file(model_path, to_model_file(m, "d", "0:2", 2));
            const PixelLaserModel back = load_pixellaser_model(model_path);
            for (const SettingField& other : pixellaser_settings())
                if (other.in_model_file()) {
                    EXPECT_EQ(other.text(back), other.text(m)) << row.key << " / " << other.key;
                }
        }
        if (row.in_config_file()) {
            ++config_rows;
            write_text(config_path, train_config_yaml(m, "paper"));
            const TrainConfigFile file = read_train_config(config_path);
            ASSERT_TRUE(file.features.has_value());
            EXPECT_EQ(*file.features, "paper");
            PixelLaserModel back = base;
            for (const ModelSetting& s : file.settings)
                find_pixellaser_setting(s.key)->set(back, s.value, "", 0);
            for (const SettingField& other : pixellaser_settings())
                if (other.in_config_file()) {
                    EXPECT_EQ(other.text(back), other.text(m)) << row.key << " / " << other.key;
                }
        }
    }
    fs::remove(model_path);
    fs::remove(config_path);
    EXPECT_EQ(model_rows, 34);   // all but the 4 scan options and the training switch
    EXPECT_EQ(config_rows, 32);  // ... and not the 3 learned (image size, raw offset)
}

// The training switch is no model setting: the model file neither writes nor takes it.
TEST(PixelLaserSettings, TheRawOffsetFitIsATrainingSwitchOnly) {
    const SettingField* fit = find_pixellaser_setting("fit_raw_offset");
    ASSERT_NE(fit, nullptr);
    EXPECT_TRUE(fit->in_config_file());
    EXPECT_FALSE(fit->in_model_file());
    ASSERT_TRUE(fit->flag.has_value());
    EXPECT_EQ(std::string(fit->flag->name), "--fit-raw-offset,!--no-fit-raw-offset");
    ModelFile f = to_model_file(settings_model(), "d", "0:2", 2);
    EXPECT_EQ(f.find_setting("fit_raw_offset"), nullptr);
    f.settings.push_back({"fit_raw_offset", "false", 40});
    EXPECT_THROW(from_model_file(f, "m.yaml"), Error);
}

// The flags' ranges: what `train` has always checked.
TEST(PixelLaserSettings, RangesAreTheFlagsRanges) {
    const SettingField& n = *find_pixellaser_setting("knn.neighbors");
    EXPECT_EQ(n.range_problem(10), "");
    EXPECT_EQ(n.range_problem(129), "must be in [1, 128], got 129");
    EXPECT_EQ(find_pixellaser_setting("knn.threshold")->range_problem(0), "must be > 0, got 0");
    EXPECT_EQ(find_pixellaser_setting("search.confirm_patches")->range_problem(0),
              "must be >= 1, got 0");
    EXPECT_EQ(find_pixellaser_setting("features.hsv_smoothing")->range_problem(3), "");
    EXPECT_EQ(find_pixellaser_setting("features.hsv_smoothing")->range_problem(4),
              "must be one of 1,3,5, got 4");
    EXPECT_EQ(find_pixellaser_setting("search.patch_size")->range_problem(1e9), "");  // no flag
}

// ---- bad train config files: one line naming file:line and the key ----------------------------

std::string config_refusal(const std::string& text) {
    const fs::path p = settings_scratch("bad.yaml");
    write_text(p, text);
    try {
        read_train_config(p);
    } catch (const Error& e) {
        fs::remove(p);
        const std::string what = e.what();
        const std::string prefix = p.string() + ":";
        EXPECT_EQ(what.rfind(prefix, 0), 0u) << what;
        EXPECT_EQ(what.find('\n'), std::string::npos) << what;
        return what.substr(prefix.size());
    }
    fs::remove(p);
    ADD_FAILURE() << "accepted: " << text;
    return "";
}

TEST(TrainConfigFile, BadContentIsRefusedNamingTheLineAndKey) {
    EXPECT_EQ(config_refusal("knn.neighbors: 5\nknn.neighbours: 5\n"),
              "2: unknown key 'knn.neighbours'");
    EXPECT_EQ(config_refusal("knn.neighbors: five\n").substr(0, 17), "1: knn.neighbors:");
    EXPECT_EQ(config_refusal("knn.neighbors: 2.5\n").substr(0, 17), "1: knn.neighbors:");
    EXPECT_EQ(config_refusal("\nknn.threshold: .nan\n").substr(0, 17), "2: knn.threshold:");
    EXPECT_EQ(config_refusal("knn.threshold: nan\n").substr(0, 17), "1: knn.threshold:");
    EXPECT_EQ(config_refusal("knn.neighbors: 500\n"),
              "1: knn.neighbors: must be in [1, 128], got 500");
    EXPECT_EQ(config_refusal("knn.threshold: 0\n"), "1: knn.threshold: must be > 0, got 0");
    EXPECT_EQ(config_refusal("search.beam_edges: yes\n"),
              "1: search.beam_edges: expected true or false, got 'yes'");
    EXPECT_EQ(config_refusal("search.snap_edge: blue\n").substr(0, 20), "1: search.snap_edge:");
    EXPECT_EQ(config_refusal("- knn.neighbors: 5\n").substr(0, 2), "1:");
    EXPECT_NE(config_refusal("- knn.neighbors: 5\n").find("not a list"), std::string::npos);
    EXPECT_NE(config_refusal("just text\n").find("not a single value"), std::string::npos);
    EXPECT_NE(
        config_refusal("knn:\n  neighbors: 5\n").find("1: knn: expected a value (keys are dotted"),
        std::string::npos);
    EXPECT_EQ(config_refusal("knn.neighbors: 5\nknn.neighbors: 6\n"),
              "2: knn.neighbors: given twice");
    EXPECT_EQ(config_refusal("search.raw_offset_px: 2\n"),
              "1: 'search.raw_offset_px' is not a training setting (learned by training, not set)");
    EXPECT_EQ(config_refusal("scan.range_max_m: 9\n"),
              "1: 'scan.range_max_m' is not a training setting (a scan's option: the dataset "
              "gives it)");
    // A value its own flag would take but the config's checks refuse: the key's line.
    EXPECT_EQ(config_refusal("knn.neighbors: 5\nsearch.patch_size: 0\n").substr(0, 20),
              "2: search.patch_size");
}

TEST(TrainConfigFile, AGoodFileGivesItsSettingsInOrder) {
    const fs::path p = settings_scratch("good.yaml");
    write_text(p,
               "# a comment\nknn.neighbors: 5\nfeatures: red_mean,green_mean\n"
               "search.snap_edge: grey\nfit_raw_offset: false\n");
    const TrainConfigFile f = read_train_config(p);
    fs::remove(p);
    ASSERT_EQ(f.settings.size(), 3u);
    EXPECT_EQ(f.settings[0].key, "knn.neighbors");
    EXPECT_EQ(f.settings[0].value, "5");
    EXPECT_EQ(f.settings[0].line, 2);
    EXPECT_EQ(f.settings[2].key, "fit_raw_offset");
    EXPECT_EQ(f.settings[2].line, 5);
    EXPECT_EQ(f.features.value_or(""), "red_mean,green_mean");
}

}  // namespace
}  // namespace monoscan::io
