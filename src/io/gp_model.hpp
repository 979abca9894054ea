#pragma once
// Model files of the column range functions (scan/gp_range.hpp: C1-C8), as JSON:
// {"format": "monoscan-gp-range", "version": 1, "image_kind", "image_width", "image_height",
//  "features", "edges": {...}, "pca": {mean, basis, eigenvalues, row_step} (PCA-GP only),
//  "parametric": {m, horizon_row, b, rms_m} (C1-C4 only), "gp": {scaler, hyper, y_mean, Zs,
//  w, V} (GP only), "gbp", "smoothing_length_rad", "range_min_m", "range_max_m", ...}.
// Matrices are arrays of rows. Documented in docs/gp.md.

#include <filesystem>

#include "scan/gp_range.hpp"

namespace monoscan::io {

/// Writes atomically. Throws monoscan::Error naming the file on failure.
void write_gp_model(const std::filesystem::path& path, const scan::GpRangeModel& model);
/// Throws monoscan::Error naming the file and what is wrong (not JSON, another format, a
/// missing key, sizes that disagree).
scan::GpRangeModel read_gp_model(const std::filesystem::path& path);

}  // namespace monoscan::io
