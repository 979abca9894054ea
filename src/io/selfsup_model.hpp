#pragma once
// Model files of the self-supervised classifiers (Maier et al. IV-B, IV-C; docs/selfsup.md):
// one JSON file holding everything `scan` and `eval` need to classify a frame as training
// left it, so that a model trained once is used unchanged:
//
//   {"format": "monoscan-selfsup-model", "version": 1,
//    "classifier": "fused" | "colour" | "texture",     // which picture is I_p
//    "image_width", "image_height",
//    "settings": {"colour": {...}, "texture": {...}, "relaxation": {...}, "max_training_error"},
//    "colour": {"table": [[P(trav | hue bin, sat bin), ...], ...]},   // hue_bins x sat_bins
//    "texture": {"grid": {...}, "mean": [...], "scale": [...],        // the standardisation
//                "svm": {"C", "gamma", "rho", "prob_a", "prob_b", "labels", "class_sv",
//                        "support_vectors": [[...13 standardised features...], ...], "coef"}},
//    "relaxation": {"r": [8 directions][2][2], "prior": [2]},
//    "training": {"dataset", "frame", "labels", "training_error", "learnable", ...}}
//
// The SVM is stored as its numbers (not libsvm's own text file beside it, nor that text
// embedded): one file to copy, every number checked finite by the same reader that names the
// field, and the model rebuilt in memory (classify::TextureClassifier::restore) without a
// temporary file. Doubles are written in their shortest exact form, so a model reads back
// bit-identical.

#include <filesystem>
#include <string>

#include "classify/fusion.hpp"
#include "pipeline/selfsup_scanner.hpp"

namespace monoscan::io {

struct SelfSupModel {
    static constexpr int kVersion = 1;
    pipeline::SelfSupOutput classifier = pipeline::SelfSupOutput::kFused;
    classify::FusedConfig config;
    classify::FusedModelParts parts;
    int image_width = 0, image_height = 0;
    // Where it came from (for the record).
    std::string training_dataset;  ///< the dataset folder's name (no machine path)
    int training_frame = 0;
    std::string labels;  ///< sweep, depth, mask or truth
    classify::FusedTrainReport report;
};

/// Writes atomically. Throws std::invalid_argument when the model is not trained.
void write_selfsup_model(const std::filesystem::path& path, const SelfSupModel& model);
/// Throws monoscan::Error "file: field: what" on a missing file, bad JSON, another format or
/// version, a missing or non-finite number, sizes that disagree.
SelfSupModel read_selfsup_model(const std::filesystem::path& path);
/// True when the file starts as a self-supervised model file (its "format" comes first).
bool is_selfsup_model_file(const std::filesystem::path& path);

}  // namespace monoscan::io
