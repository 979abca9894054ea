#pragma once
// A planar range scan with ROS sensor_msgs/LaserScan semantics, plus a range standard deviation
// per beam. Beam i looks along angle_min + i * angle_increment (radians, counter-clockwise from
// the robot's x axis). A range of +inf means "no obstacle within range_max" (the beam saw free
// space up to range_max); NaN means the beam is invalid (no information at all).

#include <cstddef>
#include <vector>

namespace monoscan {

struct RangeScan {
    double stamp = 0.0;            ///< seconds
    double angle_min = 0.0;        ///< radians, bearing of beam 0
    double angle_increment = 0.0;  ///< radians between consecutive beams (negative allowed)
    double range_min = 0.0;        ///< metres; finite ranges below are invalid
    double range_max = 0.0;        ///< metres; finite ranges above are invalid
    std::vector<float> ranges;     ///< metres, +inf or NaN as described above
    std::vector<float> sigmas;     ///< metres, one per beam (NaN where unknown); may be empty

    std::size_t size() const { return ranges.size(); }
    double angle(std::size_t i) const {
        return angle_min + static_cast<double>(i) * angle_increment;
    }
    double angle_max() const;  ///< bearing of the last beam
    /// A finite range inside [range_min, range_max]: the beam hit an obstacle.
    bool is_hit(std::size_t i) const;
    /// +inf: free space up to range_max.
    bool is_free(std::size_t i) const;
    /// Throws std::invalid_argument when the fields are inconsistent (sizes, limits).
    void validate() const;
};

}  // namespace monoscan
