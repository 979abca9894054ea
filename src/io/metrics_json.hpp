#pragma once
// The metrics file `monoscan eval` writes (DESIGN.md's keys and the project's additions,
// docs/cli.md "monoscan eval"): an EvaluationResult as JSON, NaN and infinity as null.

#include <filesystem>

#include <nlohmann/json.hpp>

#include "pipeline/evaluation.hpp"

namespace monoscan::io {

/// `dataset` and `scans` are recorded as given; range_max_m is the range the errors were
/// scored within.
nlohmann::json metrics_json(const pipeline::EvaluationResult& result,
                            const pipeline::EvaluationConfig& config,
                            const std::filesystem::path& dataset,
                            const std::filesystem::path& scans);

}  // namespace monoscan::io
