#include "scan_carmen_log.hpp"

#include "core/pose2.hpp"

namespace monoscan::cli {

io::CarmenLaser frame_carmen_laser(const io::FrameRecord& frame, const RangeScan& scan) {
    io::CarmenLaser laser;
    laser.scan = scan;
    const Pose2 pose = frame.gt_pose ? *frame.gt_pose : frame.odom.value_or(Pose2{});
    laser.laser_pose = pose;
    laser.robot_pose = frame.odom.value_or(pose);
    laser.host = "monoscan";
    laser.logger_timestamp = frame.stamp;
    return laser;
}

}  // namespace monoscan::cli
