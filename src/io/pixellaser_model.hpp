#pragma once
// Model files <-> PixelLaserModel: the settings through io/pixellaser_settings' table, the
// version 1 migration, and the checks that a file fits the model it describes (io/model_file
// knows the file's layout, this file what its settings mean).

#include <filesystem>
#include <string>

#include "io/model_file.hpp"
#include "pipeline/pixellaser.hpp"

namespace monoscan::io {

/// PixelLaserModel -> file contents (every setting of its config, its standardisation, its
/// samples) with a note of the training data (`dataset` is recorded as given: callers pass a
/// name, not a machine's absolute path).
ModelFile to_model_file(const pipeline::PixelLaserModel& model, const std::string& dataset,
                        const std::string& frames, int frame_count);

/// File contents -> model: throws monoscan::Error(path, line, ...) on an unknown method or
/// feature name, an unknown setting, a bad value, or a model that fails validation.
pipeline::PixelLaserModel from_model_file(const ModelFile& file, const std::filesystem::path& path);

/// read_model_file + from_model_file.
pipeline::PixelLaserModel load_pixellaser_model(const std::filesystem::path& path);

}  // namespace monoscan::io
