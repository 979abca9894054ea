#include "core/camera_model.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace monoscan {

Eigen::Isometry3d CameraModel::T_robot_camera() const {
    Eigen::Matrix3d R_level;
    R_level << 0, 0, 1,  //
        -1, 0, 0,        //
        0, -1, 0;
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(mounting.yaw_rad, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(mounting.pitch_rad, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(mounting.roll_rad, Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix() *
                              R_level;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = R;
    T.translation() = Eigen::Vector3d(mounting.x_m, mounting.y_m, mounting.height_m);
    return T;
}

Eigen::Vector2d CameraModel::distort(const Eigen::Vector2d& n) const {
    const auto [k1, k2, p1, p2, k3] = distortion;
    const double x = n.x(), y = n.y();
    const double r2 = x * x + y * y;
    const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
    return {x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x),
            y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y};
}

Eigen::Vector2d CameraModel::undistort(const Eigen::Vector2d& d) const {
    if (!has_distortion()) return d;
    const auto [k1, k2, p1, p2, k3] = distortion;
    Eigen::Vector2d n = d;
    for (int it = 0; it < 30; ++it) {
        const double x = n.x(), y = n.y();
        const double r2 = x * x + y * y;
        const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
        const double dx = 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x);
        const double dy = p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y;
        const Eigen::Vector2d next((d.x() - dx) / radial, (d.y() - dy) / radial);
        const bool converged = (next - n).squaredNorm() < 1e-24;
        n = next;
        if (converged) break;
    }
    return n;
}

std::optional<Eigen::Vector2d> CameraModel::project(const Eigen::Vector3d& p) const {
    if (p.z() <= 1e-3) return std::nullopt;
    const Eigen::Vector2d d = distort({p.x() / p.z(), p.y() / p.z()});
    return Eigen::Vector2d(fx * d.x() + cx, fy * d.y() + cy);
}

Eigen::Vector3d CameraModel::ray(const Eigen::Vector2d& pixel) const {
    const Eigen::Vector2d n = undistort({(pixel.x() - cx) / fx, (pixel.y() - cy) / fy});
    return {n.x(), n.y(), 1.0};
}

bool CameraModel::has_distortion() const {
    for (double k : distortion)
        if (k != 0.0) return true;
    return false;
}

bool CameraModel::contains(const Eigen::Vector2d& px) const {
    return px.x() >= 0.0 && px.y() >= 0.0 && px.x() < width && px.y() < height;
}

void CameraModel::validate() const {
    auto require = [](bool ok, const char* field, const std::string& why) {
        if (!ok) throw std::invalid_argument(std::string("camera: ") + field + " " + why);
    };
    require(width > 0 && height > 0, "image_width/image_height", "must be positive");
    require(std::isfinite(fx) && fx > 0, "fx", "must be a positive number");
    require(std::isfinite(fy) && fy > 0, "fy", "must be a positive number");
    require(std::isfinite(cx) && std::isfinite(cy), "cx/cy", "must be finite");
    for (double k : distortion)
        require(std::isfinite(k), "distortion_coefficients", "must be finite");
    require(std::isfinite(mounting.height_m) && mounting.height_m > 0, "mounting.height_m",
            "must be above the floor (> 0)");
    require(std::isfinite(mounting.pitch_rad) && std::abs(mounting.pitch_rad) < 1.5707,
            "mounting.pitch", "must be within (-90, 90) degrees");
    require(std::isfinite(mounting.roll_rad) && std::isfinite(mounting.yaw_rad) &&
                std::isfinite(mounting.x_m) && std::isfinite(mounting.y_m),
            "mounting", "must be finite");
}

}  // namespace monoscan
