#pragma once
// The steps of `monoscan map` (cmd_map.cpp orchestrates them): the extent check before any cell
// is allocated, the scans inserted at their poses, and the reflection picture.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "io/scan_sequence.hpp"
#include "mapping/config.hpp"
#include "mapping/log_odds_update.hpp"
#include "mapping/reflection_map.hpp"
#include "mapping/scan_cut.hpp"

namespace monoscan::cli {

/// Before any cell is allocated: the grid that holds every beam end of scans [first, last) at
/// their reference (`gt`) or odometry poses (as the inserter places them: hits at their range,
/// no-return beams at range_max) stays within config.max_cells. Throws monoscan::Error naming
/// the scan that pushes it past by its line.
void check_map_extent(const io::ScanSequence& seq, int first, int last, bool gt,
                      const mapping::ScanCut& cut, const mapping::MappingConfig& config);

/// The scans [first, last) cut to `cut` and inserted at their reference (`gt`) or odometry
/// poses; scans without that pose are skipped, and scans whose confidence is under
/// `min_confidence` (pipeline/scan_confidence.hpp: degraded frames) are not trusted.
struct BuiltMap {
    mapping::OccupancyGrid grid;
    mapping::ReflectionMap reflection;  ///< filled with `reflection` only
    std::vector<Eigen::Vector2d> path;  ///< the poses of the inserted scans
    int inserted = 0, skipped = 0, unconfident = 0;
    int with_confidence = 0;  ///< scans that carry a confidence at all (a laser's do not)
};
/// Throws monoscan::Error naming the scan's line for a scan the cut refuses.
BuiltMap build_map(const io::ScanSequence& seq, int first, int last, bool gt,
                   const mapping::ScanCut& cut, const mapping::MappingConfig& config,
                   double min_confidence, bool reflection, bool quiet);

/// Reflection probability as grey: black = always reflects, white = never, blue = unseen.
cv::Mat reflection_picture(const mapping::ReflectionMap& reflection);

}  // namespace monoscan::cli
