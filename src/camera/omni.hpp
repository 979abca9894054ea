#pragma once
// Catadioptric (omnidirectional) image -> panorama (Plagemann et al. IV): the ring between the
// inner and outer mirror radii around the mirror centre is unwarped with a precomputed polar
// map, so that each panorama column is one bearing and each row one radius; range functions
// are then learned per column. One cv::remap per frame.
//
// Bearing convention: column c looks along bearing theta(c) = 2 pi c / columns, measured
// counter-clockwise as seen on the image from the image's +u axis (right): the image pixel is
// centre + r (cos theta, -sin theta). Row 0 is the outer radius, the last row the inner one.

#include <opencv2/core.hpp>

namespace monoscan::camera {

struct OmniConfig {
    double centre_u_px = 320.0;      ///< mirror centre, image column
    double centre_v_px = 240.0;      ///< mirror centre, image row
    double inner_radius_px = 40.0;   ///< ring's inner radius (the robot / camera reflection)
    double outer_radius_px = 220.0;  ///< ring's outer radius (mirror rim)
    int columns = 720;               ///< panorama width = bearings over 360 degrees
    int rows = 0;                    ///< panorama height; 0 = outer - inner radius (1 px/px)
    void validate() const;           ///< throws std::invalid_argument naming the field
};

class OmniUnwarper {
  public:
    explicit OmniUnwarper(const OmniConfig& cfg);
    void apply(const cv::Mat& omni, cv::Mat& panorama) const;
    cv::Size size() const { return map1_.size(); }
    double bearing_of_column(double column) const;  ///< radians, in [0, 2 pi)
    double column_of_bearing(double bearing_rad) const;
    double radius_of_row(double row) const;  ///< pixels from the mirror centre

  private:
    OmniConfig cfg_;
    int rows_ = 0;
    cv::Mat map1_, map2_;
};

}  // namespace monoscan::camera
