#include "io/map_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

#include "io/map_render.hpp"

namespace monoscan::io {
namespace {

constexpr int kMapFont = cv::FONT_HERSHEY_SIMPLEX;

// A round length (1, 2 or 5 x 10^k metres) near `target`.
double map_round_length(double target) {
    const double mag = std::pow(10.0, std::floor(std::log10(target)));
    for (const double f : {5.0, 2.0, 1.0})
        if (f * mag <= target) return f * mag;
    return mag;
}

}  // namespace

MapPicture map_picture(const mapping::OccupancyGrid& grid, double margin_m,
                       const std::vector<Eigen::Vector2d>& include, int max_px) {
    const mapping::GridGeometry& g = grid.geometry();
    // The walls' extent along each axis without the outer 0.5 % of them on either side: the
    // free cells of a laser's long rays (through a window, down a corridor) reach far beyond
    // the building, so a box around every known cell is mostly unknown (intel: 184 x 175 m
    // for a 30 m building), and a few stray hits out there would stretch it again. Cells more
    // likely occupied than free count as walls; without any, every known cell counts.
    std::vector<std::size_t> per_x(static_cast<std::size_t>(g.width()), 0),
        per_y(static_cast<std::size_t>(g.height()), 0);
    std::size_t known = 0;
    for (const bool walls : {true, false}) {
        for (int y = 0; y < g.height(); ++y)
            for (int x = 0; x < g.width(); ++x) {
                const float l = grid.at({x, y});
                if (walls ? l > 0.0f : l != 0.0f) ++per_x[x], ++per_y[y], ++known;
            }
        if (known > 0) break;
    }
    const auto trimmed = [known](const std::vector<std::size_t>& counts, int& lo, int& hi) {
        const std::size_t cut = known / 200;  // 0.5 %
        std::size_t sum = 0;
        lo = 0;
        while (lo + 1 < static_cast<int>(counts.size()) && sum + counts[lo] <= cut)
            sum += counts[lo++];
        sum = 0;
        hi = static_cast<int>(counts.size()) - 1;
        while (hi > lo && sum + counts[hi] <= cut) sum += counts[hi--];
    };
    int x0 = g.width(), y0 = g.height(), x1 = -1, y1 = -1;
    if (known > 0) {
        trimmed(per_x, x0, x1);
        trimmed(per_y, y0, y1);
    }
    for (const auto& p : include) {
        const mapping::CellIndex c = g.cell_of(p);
        x0 = std::min(x0, c.x), x1 = std::max(x1, c.x), y0 = std::min(y0, c.y),
        y1 = std::max(y1, c.y);
    }
    if (x1 < x0) x0 = 0, y0 = 0, x1 = g.width() - 1, y1 = g.height() - 1;  // nothing known
    const int m = static_cast<int>(std::ceil(margin_m / g.resolution()));
    x0 -= m, y0 -= m, x1 += m, y1 += m;
    MapPicture pic;
    pic.view =
        mapping::GridGeometry(g.resolution(), g.origin() + g.resolution() * Eigen::Vector2d(x0, y0),
                              x1 - x0 + 1, y1 - y0 + 1);
    mapping::OccupancyGrid window(pic.view, 0.0f);
    for (int y = 0; y < pic.view.height(); ++y)
        for (int x = 0; x < pic.view.width(); ++x)
            window.at({x, y}) = grid.value_or_fill({x + x0, y + y0});
    const int longer = std::max(pic.view.width(), pic.view.height());
    pic.scale = std::clamp(max_px / std::max(1, longer), 1, 8);
    pic.image = render_grid(window, pic.scale);
    return pic;
}

std::vector<std::pair<cv::Scalar, std::string>> map_legend_cells() {
    return {{cv::Scalar(255, 255, 255), "free"},
            {cv::Scalar(0, 0, 0), "occupied"},
            {cv::Scalar(205, 205, 205), "unknown"}};
}

cv::Mat finish_map_picture(const MapPicture& pic,
                           const std::vector<std::pair<cv::Scalar, std::string>>& legend) {
    const cv::Mat& map = pic.image;
    const int width = std::max(map.cols, 320);
    const double px_per_m = pic.scale / pic.view.resolution();
    // The legend flows in rows of entries of at most `width` pixels.
    std::vector<int> entry_w;
    for (const auto& e : legend) {
        int base = 0;
        entry_w.push_back(cv::getTextSize(e.second, kMapFont, 0.45, 1, &base).width + 40);
    }
    int rows = legend.empty() ? 0 : 1, x = 10;
    for (const int w : entry_w) {
        if (x + w > width && x > 10) ++rows, x = 10;
        x += w;
    }
    const int band = 36 + 22 * rows;
    cv::Mat out(map.rows + band, width, CV_8UC3, cv::Scalar(255, 255, 255));
    map.copyTo(out(cv::Rect(0, 0, map.cols, map.rows)));
    cv::rectangle(out, cv::Rect(0, 0, map.cols, map.rows), cv::Scalar(150, 150, 150), 1);
    const double bar_m = map_round_length(width / 5.0 / px_per_m);
    const int bar_px = static_cast<int>(std::lround(bar_m * px_per_m));
    const int by = map.rows + 18;
    cv::rectangle(out, cv::Rect(10, by - 4, bar_px, 6), cv::Scalar(0, 0, 0), cv::FILLED);
    char label[32];
    std::snprintf(label, sizeof label, "%g m", bar_m);
    cv::putText(out, label, {bar_px + 18, by + 3}, kMapFont, 0.45, cv::Scalar(0, 0, 0), 1,
                cv::LINE_AA);
    x = 10;
    int y = by + 24;
    for (std::size_t i = 0; i < legend.size(); ++i) {
        if (x + entry_w[i] > width && x > 10) x = 10, y += 22;
        cv::rectangle(out, cv::Rect(x, y - 10, 22, 12), legend[i].first, cv::FILLED);
        cv::rectangle(out, cv::Rect(x, y - 10, 22, 12), cv::Scalar(90, 90, 90), 1);
        cv::putText(out, legend[i].second, {x + 28, y}, kMapFont, 0.45, cv::Scalar(0, 0, 0), 1,
                    cv::LINE_AA);
        x += entry_w[i];
    }
    return out;
}

void draw_start_end(cv::Mat& image, const mapping::GridGeometry& view, int scale,
                    const Eigen::Vector2d& start, const Eigen::Vector2d& end,
                    const cv::Scalar& start_bgr, const cv::Scalar& end_bgr, int radius_px) {
    const cv::Point2d s = to_pixel(view, scale, start), e = to_pixel(view, scale, end);
    const cv::Point si(static_cast<int>(std::lround(s.x)), static_cast<int>(std::lround(s.y)));
    const cv::Point ei(static_cast<int>(std::lround(e.x)), static_cast<int>(std::lround(e.y)));
    cv::circle(image, si, radius_px + 1, cv::Scalar(0, 0, 0), cv::FILLED, cv::LINE_AA);
    cv::circle(image, si, radius_px, start_bgr, cv::FILLED, cv::LINE_AA);
    const cv::Rect box(ei.x - radius_px, ei.y - radius_px, 2 * radius_px, 2 * radius_px);
    cv::rectangle(image, box + cv::Size(2, 2) - cv::Point(1, 1), cv::Scalar(0, 0, 0), cv::FILLED);
    cv::rectangle(image, box, end_bgr, cv::FILLED);
}

cv::Mat particle_step_picture(const MapPicture& base, const std::vector<Eigen::Vector2d>& track,
                              const std::vector<Pose2>& particles,
                              const std::vector<double>& weights, const std::optional<Pose2>& truth,
                              const Pose2& estimate) {
    MapPicture pic = base;
    pic.image = base.image.clone();
    draw_polyline(pic.image, pic.view, pic.scale, track, {200, 120, 0}, 1);
    draw_particles(pic.image, pic.view, pic.scale, particles, weights);
    if (truth) draw_pose(pic.image, pic.view, pic.scale, *truth, {255, 0, 0}, 0.2);
    draw_pose(pic.image, pic.view, pic.scale, estimate, {255, 0, 255}, 0.2);
    if (!track.empty())
        draw_start_end(pic.image, pic.view, pic.scale, track.front(), {estimate.x, estimate.y},
                       {0, 160, 0}, {255, 0, 255}, 4);
    auto legend = map_legend_cells();
    legend.insert(legend.end(), {{cv::Scalar(0, 255, 0), "particle, likeliest"},
                                 {cv::Scalar(0, 0, 255), "particle, least likely"},
                                 {cv::Scalar(255, 0, 0), "true pose"},
                                 {cv::Scalar(255, 0, 255), "estimate (square: now)"},
                                 {cv::Scalar(0, 160, 0), "start of the track"}});
    return finish_map_picture(pic, legend);
}

}  // namespace monoscan::io
