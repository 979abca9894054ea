#include "mount_jobs.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "camera/floor_from_depth.hpp"
#include "camera/mount.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "core/units.hpp"
#include "io/images.hpp"
#include "io/progress.hpp"
#include "io/text.hpp"

namespace monoscan::cli {

void print_mounting(const char* label, const CameraMounting& m) {
    std::printf("%s: height %.4f m, pitch %.3f deg, roll %.3f deg\n", label, m.height_m,
                m.pitch_rad / kDeg, m.roll_rad / kDeg);
}

CameraMounting mounting_from_depth(const MountOptions& o, const CameraModel& cam, bool quiet) {
    if (o.depth.empty()) throw UsageError("--from depth needs --depth <depth.png> (one or more)");
    io::Progress progress("fitting floor planes", o.depth.size(), quiet);
    std::vector<CameraMounting> all;
    for (const auto& path : o.depth) {
        const cv::Mat depth = io::read_depth(path, cam.width, cam.height);
        const camera::FloorPlaneFit fit = camera::fit_floor_plane(depth, o.depth_scale_m, cam);
        progress.tick();
        if (!fit.ok()) throw Error(path.string(), 0, "no floor in the depth image: " + fit.reason);
        std::printf("%s: %d floor points of %d, rms %.4f m\n", path.filename().string().c_str(),
                    fit.inliers, fit.points_used, fit.rms_m);
        print_mounting("  mounting", fit.mounting);
        all.push_back(fit.mounting);
    }
    progress.finish();
    // Several frames of one rig: the mean, and the spread so a moving rig shows.
    CameraMounting mean = cam.mounting;
    mean.height_m = mean.pitch_rad = mean.roll_rad = 0.0;
    const double n = static_cast<double>(all.size());
    for (const auto& m : all) {
        mean.height_m += m.height_m / n;
        mean.pitch_rad += m.pitch_rad / n;
        mean.roll_rad += m.roll_rad / n;
    }
    if (all.size() > 1) {
        double dh = 0, dp = 0, dr = 0;
        for (const auto& m : all) {
            dh = std::max(dh, std::abs(m.height_m - mean.height_m));
            dp = std::max(dp, std::abs(m.pitch_rad - mean.pitch_rad));
            dr = std::max(dr, std::abs(m.roll_rad - mean.roll_rad));
        }
        std::printf(
            "%zu frames: largest deviation from the mean: height %.4f m, pitch %.3f deg, "
            "roll %.3f deg\n",
            all.size(), dh, dp / kDeg, dr / kDeg);
    }
    return mean;
}

CameraMounting mounting_from_board(const MountOptions& o, const CameraModel& cam) {
    if (o.image.empty() || o.board.empty() || !(o.square_m > 0))
        throw UsageError("--from board needs --image, --board <cols>x<rows> and --square <m>");
    camera::ChessboardSpec board;
    try {
        board = camera::ChessboardSpec::parse(o.board, o.square_m);
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
    const cv::Mat image = io::read_color_image(o.image, cam.width, cam.height);
    const camera::BoardMounting m = camera::mount_from_board_image(image, board, cam);
    if (!m.ok) throw Error(o.image.string(), 0, m.reason);
    std::printf("board pose found, reprojection rms %.3f px\n", m.rms_px);
    return m.mounting;
}

CameraMounting mounting_from_pairs(const MountOptions& o, const CameraModel& cam) {
    if (o.pairs.empty())
        throw UsageError("--from pairs needs --pair <row>,<distance_m> (at least 5 times)");
    std::vector<std::pair<double, double>> pairs;
    for (const auto& text : o.pairs) {
        const auto fields = io::split(text, ',');
        double row = 0, distance = 0;
        if (fields.size() != 2 || !io::parse_double(io::trim(fields[0]), row) ||
            !io::parse_double(io::trim(fields[1]), distance))
            throw UsageError("--pair must be <row>,<distance_m> (got '" + text + "')");
        pairs.emplace_back(row, distance);
    }
    const double column = std::isnan(o.column) ? cam.cx : o.column;
    const camera::PairsMounting m = camera::mount_from_row_distances(pairs, cam, column);
    if (!m.ok) throw Error("--pair: cannot fit a mounting: " + m.reason);
    std::printf("D = m / (row - horizon) + b: m %.4f m*px, horizon %.2f px, b %.4f m, rms %.4f m\n",
                m.empirical.m, m.empirical.horizon_row, m.empirical.b, m.empirical.rms_m);
    std::printf("%-10s %-12s %-12s\n", "row", "distance_m", "residual_m");
    for (std::size_t i = 0; i < pairs.size(); ++i)
        std::printf("%-10.2f %-12.4f %-12.4f\n", pairs[i].first, pairs[i].second, m.residuals_m[i]);
    std::printf("camera model fit: rms %.4f m (roll is not observable from one column: kept)\n",
                m.rms_m);
    return m.mounting;
}

}  // namespace monoscan::cli
