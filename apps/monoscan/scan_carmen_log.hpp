#pragma once
// The laser lines of the CARMEN log that `monoscan scan` and `monoscan flood` write beside
// scans.jsonl (scans.carmen).

#include "core/range_scan.hpp"
#include "io/carmen.hpp"
#include "io/dataset.hpp"

namespace monoscan::cli {

/// The laser line of a frame's scan: at the frame's true pose (else its odometry, else the
/// origin), the robot pose the frame's odometry, stamped with the frame's stamp. The writer
/// puts the beams in CARMEN's counter-clockwise order.
io::CarmenLaser frame_carmen_laser(const io::FrameRecord& frame, const RangeScan& scan);

}  // namespace monoscan::cli
