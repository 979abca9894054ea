#include "sim/contact_sheet.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace monoscan::sim {

cv::Mat overlay_truth(const RenderedFrame& frame, const std::optional<camera::OmniConfig>& ring) {
    cv::Mat out = frame.image.clone();
    for (int v = 0; v < out.rows; ++v) {
        auto* px = out.ptr<cv::Vec3b>(v);
        for (int u = 0; u < out.cols; ++u)
            if (frame.mask.at(v, u) == Mask::kObstacle) {
                px[u][2] = static_cast<std::uint8_t>(std::min(255, px[u][2] / 2 + 128));
                px[u][1] = static_cast<std::uint8_t>(px[u][1] / 2);
                px[u][0] = static_cast<std::uint8_t>(px[u][0] / 2);
            }
    }
    if (ring) {
        const camera::OmniUnwarper panorama(*ring);
        for (std::size_t u = 0; u < frame.boundary_row.size(); ++u) {
            const float row = frame.boundary_row[u];
            if (!std::isfinite(row)) continue;
            const double theta = panorama.bearing_of_column(static_cast<double>(u));
            const double radius = panorama.radius_of_row(row);
            const cv::Point p(
                static_cast<int>(std::lround(ring->centre_u_px + radius * std::cos(theta))),
                static_cast<int>(std::lround(ring->centre_v_px - radius * std::sin(theta))));
            cv::circle(out, p, 1, cv::Scalar(0, 255, 0), cv::FILLED);
        }
        return out;
    }
    for (int u = 0; u < out.cols; ++u) {
        const float row = frame.boundary_row[static_cast<std::size_t>(u)];
        if (!std::isfinite(row)) continue;
        const int r = static_cast<int>(row);
        for (int dv = 0; dv <= 1; ++dv)
            if (r + dv < out.rows) out.at<cv::Vec3b>(r + dv, u) = cv::Vec3b(0, 255, 0);
    }
    return out;
}

cv::Mat contact_sheet(const std::vector<RenderedFrame>& frames, int columns, double scale,
                      bool pairs, const std::optional<camera::OmniConfig>& ring,
                      const std::vector<std::string>& captions) {
    if (frames.empty() || columns < 1 || !(scale > 0.0))
        throw std::invalid_argument("contact_sheet: needs frames, columns >= 1 and scale > 0");
    const int w = static_cast<int>(std::lround(frames[0].image.cols * scale));
    const int h = static_cast<int>(std::lround(frames[0].image.rows * scale));
    const int per = pairs ? 2 : 1;
    const int n = static_cast<int>(frames.size());
    const int cols = std::min(columns, n), rows = (n + cols - 1) / cols;
    const int gap = 4;
    cv::Mat sheet(rows * (h + gap) + gap, cols * (per * w + (per - 1) * gap + gap) + gap, CV_8UC3,
                  cv::Scalar(40, 40, 40));
    for (int i = 0; i < n; ++i) {
        const int x0 = gap + (i % cols) * (per * w + (per - 1) * gap + gap);
        const int y0 = gap + (i / cols) * (h + gap);
        cv::Mat small;
        if (pairs) {
            cv::resize(frames[static_cast<std::size_t>(i)].image, small, {w, h}, 0, 0,
                       cv::INTER_AREA);
            small.copyTo(sheet(cv::Rect(x0, y0, w, h)));
        }
        cv::resize(overlay_truth(frames[static_cast<std::size_t>(i)], ring), small, {w, h}, 0, 0,
                   cv::INTER_AREA);
        small.copyTo(sheet(cv::Rect(x0 + (per - 1) * (w + gap), y0, w, h)));
        if (static_cast<std::size_t>(i) < captions.size()) {
            const std::string& text = captions[static_cast<std::size_t>(i)];
            int base = 0;
            const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, 0.4, 1, &base);
            const cv::Rect strip(x0, y0 + h - size.height - 8, std::min(w, size.width + 8),
                                 size.height + 8);
            sheet(strip).setTo(cv::Scalar(0, 0, 0));
            cv::putText(sheet, text, {x0 + 4, y0 + h - 5}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                        cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
        }
    }
    return sheet;
}

}  // namespace monoscan::sim
