#pragma once
// Model files: a trained traversability classifier as YAML, recording everything needed to
// reproduce and reuse it: format and version, the method, the feature set (one name per
// dimension), every setting, the standardisation of the features, where the training data came
// from, and the training samples themselves (the kNN classifier *is* its samples, PixelLaser
// 2.3). Samples are stored compactly as base64 of little-endian float32, row-major, one blob per
// class, so a 20-frame model (2 x 1280 x 6 floats) is about 85 kB.
//
//   format: monoscan-model
//   version: 2
//   method: knn
//   features: [red_mean, red_var, ...]       # one name per dimension
//   settings: {k: 10, threshold: 0.8, ...}   # flat map of scalars, kept as text
//   standardization: {mean: [...], scale: [...]}   # one entry per dimension
//   training: {dataset: ..., frames: "0:20", frame_count: 20}
//   samples:
//     traversable: {count: 1280, data: <base64>}
//     obstacle: {count: 1280, data: <base64>}
//
// This layer knows the file format only; what the settings mean belongs to the caller, which
// can point at the exact line of a bad setting through Setting::line.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace monoscan::io {

struct ModelSetting {
    std::string key;
    std::string value;  ///< scalar as written
    int line = 0;       ///< 1-based line in the file it was read from (0 when not read)
};

struct ModelFile {
    /// 2: every setting of the method is in the file, and none of a scan's options (beam count,
    /// range limits: the dataset's, given when scanning). Version 1 files (settings that were
    /// added later are absent, and a scan's options present) are read; what they mean is
    /// io/pixellaser_model's migration.
    static constexpr int kVersion = 2;
    static constexpr int kOldestVersion = 1;
    int version = kVersion;  ///< as read; written files are always kVersion
    std::string method = "knn";
    std::vector<std::string> features;          ///< one name per feature dimension
    std::vector<ModelSetting> settings;         ///< in file order; keys unique
    std::vector<double> standardization_mean;   ///< per dimension
    std::vector<double> standardization_scale;  ///< per dimension (divide by it)
    std::string training_dataset;               ///< free text: the dataset folder trained on
    std::string training_frames;                ///< the --frames selection, e.g. "0:20"
    int training_frame_count = 0;
    std::vector<float> traversable;  ///< row-major, features.size() values per sample
    std::vector<float> obstacle;     ///< row-major, features.size() values per sample

    std::size_t dims() const { return features.size(); }
    /// The setting's value, or nullptr when absent.
    const ModelSetting* find_setting(const std::string& key) const;
};

/// Reads a model file. Throws monoscan::Error "file:line: what" on a missing file, bad YAML,
/// another format or version, unknown or missing keys, sample data whose size does not match
/// the feature count, or standardisation entries that do not match it.
ModelFile read_model_file(const std::filesystem::path& path);

/// Writes atomically. Throws std::invalid_argument when the model is inconsistent (the same
/// checks the reader makes).
void write_model_file(const std::filesystem::path& path, const ModelFile& model);

/// Base64 (RFC 4648, with padding) of little-endian float32 values, and back. decode throws
/// std::invalid_argument on characters outside the alphabet or a length not a multiple of 4
/// bytes of payload.
std::string encode_floats_base64(const std::vector<float>& values);
std::vector<float> decode_floats_base64(const std::string& text);

}  // namespace monoscan::io
