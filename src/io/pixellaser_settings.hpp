#pragma once
// The one table of PixelLaserModel's settings: for each field of PixelLaserConfig (and the
// model's image size) its stable key, its type, where it lives (model file, training config
// file, command line) and, for the user's knobs, its `train` flag with the flag's help text and
// range. The model file (io/pixellaser_model), `train --config` (io/train_config) and train's
// flags (apps/monoscan/train_knn_options.cpp) all go through it, so a new knob is one row here.

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "io/model_file.hpp"
#include "pipeline/pixellaser.hpp"
#include "segment/column_search.hpp"

namespace monoscan::io {

/// Where a setting lives.
enum class SettingRole {
    knob,      ///< a trainable setting: model file, `train --config` file, maybe a flag
    learned,   ///< found by training or from the frames (image size, raw offset): model file only
    training,  ///< a training step's switch: config file and flag; its effect is in the model
    scan,  ///< a scan's option (beam count, range limits): in neither (version 1 files had them)
};

/// A flag's check of its value, as train's flags have always checked it.
enum class FlagCheck { none, at_least, greater_than, in_range, one_of };

/// The `train` flag of a setting (the CLI contract: docs/cli.md).
struct SettingFlag {
    const char* name;  ///< CLI11 names: "--neighbors", or "--beam-edges,!--no-beam-edges"
    const char* help;
    int position;  ///< its place among train's PixelLaser flags in `train --help` (ascending)
    FlagCheck check = FlagCheck::none;
    double lo = 0.0, hi = 0.0;     ///< at_least / greater_than: lo; in_range: [lo, hi]
    const char* one_of = nullptr;  ///< one_of: the allowed values, comma-separated
    bool is_switch = false;        ///< a bool given without a value (add_flag), else "true|false"
};

using IntRef = int& (*)(pipeline::PixelLaserModel&);
using DoubleRef = double& (*)(pipeline::PixelLaserModel&);
using BoolRef = bool& (*)(pipeline::PixelLaserModel&);
using SnapEdgeRef = segment::SnapEdge& (*)(pipeline::PixelLaserModel&);

struct SettingField {
    const char* key;  ///< as in a model file's `settings` and a `train --config` file
    SettingRole role;
    std::variant<IntRef, DoubleRef, BoolRef, SnapEdgeRef> ref;  ///< the field it is
    std::optional<SettingFlag> flag;

    /// In a model file / a `train --config` file.
    bool in_model_file() const { return role == SettingRole::knob || role == SettingRole::learned; }
    bool in_config_file() const {
        return role == SettingRole::knob || role == SettingRole::training;
    }
    /// The value as a file writes it ("10", "0.8", "true", "colour").
    std::string text(const pipeline::PixelLaserModel& model) const;
    /// Parses `value` into the field. Throws monoscan::Error(file, line, "<key>: ...") on a
    /// value of the wrong type or a non-finite number (the range is range_problem's).
    void set(pipeline::PixelLaserModel& model, const std::string& value, const std::string& file,
             int line) const;
    /// "" when `value` passes the flag's check, else "must be in [1, 128], got 200".
    std::string range_problem(double value) const;
};

/// Every setting, in model-file order.
const std::vector<SettingField>& pixellaser_settings();
/// The row of `key`, or nullptr.
const SettingField* find_pixellaser_setting(std::string_view key);

/// The line of the setting that a config check's message names ("knn.threshold must be ..."),
/// among `settings`; 0 when it names none of them.
int line_named_by(const std::string& message, const std::vector<ModelSetting>& settings);

}  // namespace monoscan::io
