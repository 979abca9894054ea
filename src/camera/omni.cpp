#include "camera/omni.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace monoscan::camera {

void OmniConfig::validate() const {
    auto require = [](bool ok, const char* field) {
        if (!ok) throw std::invalid_argument(std::string("omni: invalid ") + field);
    };
    require(std::isfinite(centre_u_px) && std::isfinite(centre_v_px), "centre_u_px/centre_v_px");
    require(inner_radius_px >= 0.0 && std::isfinite(inner_radius_px), "inner_radius_px");
    require(outer_radius_px > inner_radius_px && std::isfinite(outer_radius_px),
            "outer_radius_px (must exceed inner_radius_px)");
    require(columns >= 4 && columns <= 20000, "columns");
    require(rows >= 0 && rows <= 20000, "rows");
}

OmniUnwarper::OmniUnwarper(const OmniConfig& cfg) : cfg_(cfg) {
    cfg.validate();
    rows_ =
        cfg.rows > 0
            ? cfg.rows
            : std::max(2, static_cast<int>(std::lround(cfg.outer_radius_px - cfg.inner_radius_px)));
    cv::Mat map_x(rows_, cfg.columns, CV_32FC1), map_y(rows_, cfg.columns, CV_32FC1);
    for (int c = 0; c < cfg.columns; ++c) {
        const double theta = bearing_of_column(c);
        const double cs = std::cos(theta), sn = std::sin(theta);
        for (int r = 0; r < rows_; ++r) {
            const double radius = radius_of_row(r);
            map_x.at<float>(r, c) = static_cast<float>(cfg.centre_u_px + radius * cs);
            map_y.at<float>(r, c) = static_cast<float>(cfg.centre_v_px - radius * sn);
        }
    }
    cv::convertMaps(map_x, map_y, map1_, map2_, CV_16SC2);
}

void OmniUnwarper::apply(const cv::Mat& omni, cv::Mat& panorama) const {
    cv::remap(omni, panorama, map1_, map2_, cv::INTER_LINEAR, cv::BORDER_CONSTANT,
              cv::Scalar::all(0));
}

double OmniUnwarper::bearing_of_column(double column) const {
    return 2.0 * std::numbers::pi * column / cfg_.columns;
}

double OmniUnwarper::column_of_bearing(double bearing_rad) const {
    double b = std::fmod(bearing_rad, 2.0 * std::numbers::pi);
    if (b < 0) b += 2.0 * std::numbers::pi;
    return b * cfg_.columns / (2.0 * std::numbers::pi);
}

double OmniUnwarper::radius_of_row(double row) const {
    return cfg_.outer_radius_px -
           (cfg_.outer_radius_px - cfg_.inner_radius_px) * row / std::max(1, rows_ - 1);
}

}  // namespace monoscan::camera
