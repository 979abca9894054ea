#pragma once
// `train --config <file.yaml>`: a training configuration as a flat YAML mapping of the settings
// table's dotted keys (io/pixellaser_settings.hpp), the same keys as a model file's `settings`,
// plus `features` (as train's --features: auto, paper or names):
//
//   features: paper
//   knn.neighbors: 5
//   search.snap_edge: grey
//
// Keys are dotted, never nested: one spelling per setting, the one the model file and
// `train --print-config` write.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "io/model_file.hpp"
#include "pipeline/pixellaser.hpp"

namespace monoscan::io {

struct TrainConfigFile {
    std::optional<std::string> features;  ///< --features text, when the file gives it
    std::vector<ModelSetting> settings;   ///< in file order, each checked as its flag checks it
};

/// Reads and checks a config file. Throws monoscan::Error(path, line, ...) naming the key on:
/// a file that is not a mapping, an unknown key (or one that is not a training setting: image
/// size, learned offset, a scan's options), a nested or empty value, a value of the wrong type,
/// a non-finite number, a value outside its flag's range, a repeated key, and settings that
/// PixelLaserConfig::validate refuses.
TrainConfigFile read_train_config(const std::filesystem::path& path);

/// The training settings of `model` (every row a config file takes) and `features` as a config
/// file that read_train_config reads back to the same settings.
std::string train_config_yaml(const pipeline::PixelLaserModel& model, const std::string& features);

}  // namespace monoscan::io
