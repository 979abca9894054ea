#include "segment/flood_fill_floor.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "camera/ipm.hpp"
#include "core/config_check.hpp"

namespace monoscan::segment {

namespace {
constexpr const char* kFloodPrefix = "FloodFillConfig.";
constexpr int kBottomRows = 6;  // "near the bottom" for the virtual floor row
using config_check::non_negative;
using config_check::positive;
using config_check::require;

double grey_of(const cv::Vec3d& c) { return (c[0] + c[1] + c[2]) / 3.0; }

// The value of the q-quantile of a histogram of `total` samples.
double histogram_quantile(const std::vector<int>& hist, long total, double q) {
    const long target = static_cast<long>(std::ceil(q * static_cast<double>(total)));
    long seen = 0;
    for (std::size_t v = 0; v < hist.size(); ++v) {
        seen += hist[v];
        if (seen >= std::max(1L, target)) return static_cast<double>(v);
    }
    return static_cast<double>(hist.size() - 1);
}
}  // namespace

void FloodFillConfig::validate() const {
    require(canny_high_quantile > 0 && canny_high_quantile < 1, kFloodPrefix, "canny_high_quantile",
            "must be in (0, 1)");
    require(non_negative(canny_noise_factor), kFloodPrefix, "canny_noise_factor", "must be >= 0");
    require(positive(canny_min_high), kFloodPrefix, "canny_min_high", "must be > 0");
    require(canny_low_ratio > 0 && canny_low_ratio <= 1, kFloodPrefix, "canny_low_ratio",
            "must be in (0, 1]");
    require(work_width_px >= 0, kFloodPrefix, "work_width_px", "must be >= 0");
    require(edge_dilate_px >= 0 && edge_dilate_px <= 5, kFloodPrefix, "edge_dilate_px",
            "must be in [0, 5]");
    require(blur_px >= 1 && blur_px <= 15, kFloodPrefix, "blur_px", "must be in [1, 15]");
    require(positive(fill_range) && fill_range <= 255, kFloodPrefix, "fill_range",
            "must be in (0, 255]");
    require(config_check::non_negative(fill_range_factor), kFloodPrefix, "fill_range_factor",
            "must be >= 0");
    require(leak_retries >= 0 && leak_retries <= 8, kFloodPrefix, "leak_retries",
            "must be in [0, 8]");
    require(seed_width_fraction > 0 && seed_width_fraction <= 1, kFloodPrefix,
            "seed_width_fraction", "must be in (0, 1]");
    require(seed_height_fraction > 0 && seed_height_fraction <= 0.5, kFloodPrefix,
            "seed_height_fraction", "must be in (0, 0.5]");
    require(seed_margin_px >= 0, kFloodPrefix, "seed_margin_px", "must be >= 0");
    require(seed_grid >= 1 && seed_grid <= 64, kFloodPrefix, "seed_grid", "must be in [1, 64]");
    require(learn_frames >= 1, kFloodPrefix, "learn_frames", "must be >= 1");
    require(adapt_rate >= 0 && adapt_rate <= 1, kFloodPrefix, "adapt_rate", "must be in [0, 1]");
    require(std::isfinite(seed_brightness_ratio) && seed_brightness_ratio >= 1, kFloodPrefix,
            "seed_brightness_ratio", "must be >= 1");
    require(positive(seed_chroma_tolerance), kFloodPrefix, "seed_chroma_tolerance", "must be > 0");
    require(horizon_margin_px >= 0, kFloodPrefix, "horizon_margin_px", "must be >= 0");
    require(max_area_fraction > 0 && max_area_fraction <= 1, kFloodPrefix, "max_area_fraction",
            "must be in (0, 1]");
    require(non_negative(dark_mean) && dark_mean <= 255, kFloodPrefix, "dark_mean",
            "must be in [0, 255]");
    require(positive(target_mean) && target_mean <= 255, kFloodPrefix, "target_mean",
            "must be in (0, 255]");
    require(std::isfinite(max_gain) && max_gain >= 1, kFloodPrefix, "max_gain", "must be >= 1");
    require(non_negative(blind_mean) && blind_mean < 255, kFloodPrefix, "blind_mean",
            "must be in [0, 255)");
}

const char* flood_status_name(FloodStatus status) {
    switch (status) {
        case FloodStatus::kOk:
            return "ok";
        case FloodStatus::kLeak:
            return "leak";
        case FloodStatus::kNoEdges:
            return "no_edges";
        case FloodStatus::kNoFloorInFront:
            return "no_floor_in_front";
        case FloodStatus::kBlind:
            return "blind";
    }
    return "?";
}

FloodFillFloor::FloodFillFloor(const FloodFillConfig& config, const CameraModel& camera)
    : config_(config), full_width_(camera.width), full_height_(camera.height) {
    config_.validate();
    camera.validate();
    // Work resolution: the camera scaled by 1/k (pixel centres map as (u + 0.5) / k - 0.5).
    if (config_.work_width_px > 0 && full_width_ > config_.work_width_px)
        scale_ = (full_width_ + config_.work_width_px - 1) / config_.work_width_px;
    CameraModel work = camera;
    work.width = full_width_ / scale_;
    work.height = full_height_ / scale_;
    work.fx /= scale_;
    work.fy /= scale_;
    work.cx = (camera.cx + 0.5) / scale_ - 0.5;
    work.cy = (camera.cy + 0.5) / scale_ - 0.5;
    width_ = work.width;
    height_ = work.height;
    // The floor is seen only below the horizon (Taylor et al. 3.2, IPM): the leak guard's line.
    horizon_.resize(static_cast<std::size_t>(width_));
    for (int c = 0; c < width_; ++c) {
        const auto h = camera::horizon_row(work, c);
        const double row = h ? std::ceil(*h) : 0.0;
        horizon_[c] = static_cast<int>(std::clamp(row, 0.0, static_cast<double>(height_)));
        below_horizon_pixels_ += height_ - horizon_[c];
    }
    const int pw = std::max(1, static_cast<int>(std::lround(config_.seed_width_fraction * width_)));
    const int ph =
        std::max(1, static_cast<int>(std::lround(config_.seed_height_fraction * height_)));
    const int bottom = height_ - config_.seed_margin_px;
    patch_ = cv::Rect((width_ - pw) / 2, bottom - ph, pw, ph) & cv::Rect(0, 0, width_, height_);
    if (patch_.empty() || patch_.y < *std::max_element(horizon_.begin(), horizon_.end()))
        throw std::invalid_argument(
            "FloodFillFloor: the floor patch in front of the robot is not below the horizon");
}

std::optional<cv::Vec3d> FloodFillFloor::seed_colour() const {
    if (learned_ == 0) return std::nullopt;
    return seed_;
}

bool FloodFillFloor::patch_matches(const cv::Vec3d& c) const {
    const double gs = grey_of(seed_), gc = grey_of(c);
    if (gc <= 0 || gs <= 0) return false;
    const double ratio = gc / gs;
    if (ratio > config_.seed_brightness_ratio || ratio < 1.0 / config_.seed_brightness_ratio)
        return false;
    double chroma = 0;
    for (int k = 0; k < 3; ++k)
        chroma = std::max(chroma, std::abs(c[k] / (3 * gc) - seed_[k] / (3 * gs)));
    return chroma <= config_.seed_chroma_tolerance;
}

void FloodFillFloor::flag_all_unknown(FloodStatus status) {
    result_.status = status;
    result_.floor = Mask(full_width_, full_height_, Mask::kUnknown);
    result_.column_unknown.assign(static_cast<std::size_t>(full_width_), 1);
    result_.unknown_columns = full_width_;
    result_.fill_area = 0;
    result_.contour.clear();
}

void FloodFillFloor::to_full_resolution() {
    FloodFillResult& r = result_;
    if (scale_ == 1) return;
    // Nearest neighbour: a work pixel covers scale x scale frame pixels (the right and bottom
    // remainder of a size that does not divide repeats the last work pixel).
    Mask full(full_width_, full_height_, Mask::kObstacle);
    for (int y = 0; y < full_height_; ++y) {
        const int wy = std::min(height_ - 1, y / scale_);
        for (int x = 0; x < full_width_; ++x)
            full.at(y, x) = r.floor.at(wy, std::min(width_ - 1, x / scale_));
    }
    r.floor = std::move(full);
    std::vector<std::uint8_t> unknown(static_cast<std::size_t>(full_width_));
    r.unknown_columns = 0;
    for (int x = 0; x < full_width_; ++x) {
        unknown[x] = r.column_unknown[std::min(width_ - 1, x / scale_)];
        r.unknown_columns += unknown[x];
    }
    r.column_unknown = std::move(unknown);
    // A contour pixel is the top floor pixel: its block's top row, middle column.
    for (cv::Point& p : r.contour) p = {p.x * scale_ + (scale_ - 1) / 2, p.y * scale_};
    r.fill_area *= scale_ * scale_;
}

bool FloodFillFloor::above_horizon(const cv::Mat& region, int c, std::uint8_t value) const {
    // Rows [horizon - margin - 1, horizon) are open to the fill but see no floor; floor within
    // the margin below the horizon would be tens of metres away (41 m at 2 rows for a 320x240
    // camera 0.3 m high): a leak as well, and its boundary would be an infinite, free range.
    const int open_from = std::max(0, horizon_[c] - config_.horizon_margin_px - 1);
    const int until = std::min(height_, horizon_[c] + config_.horizon_margin_px);
    for (int y = open_from; y < until; ++y)
        if (region.at<std::uint8_t>(y, c) == value) return true;
    return false;
}

const FloodFillResult& FloodFillFloor::segment(const cv::Mat& frame) {
    if (frame.type() != CV_8UC3 || frame.cols != full_width_ || frame.rows != full_height_)
        throw std::invalid_argument("FloodFillFloor: expected a " + std::to_string(full_width_) +
                                    "x" + std::to_string(full_height_) + " BGR 8-bit frame");
    if (scale_ > 1) cv::resize(frame, small_, {width_, height_}, 0, 0, cv::INTER_AREA);
    const cv::Mat& bgr = scale_ > 1 ? small_ : frame;
    FloodFillResult& r = result_;
    r = FloodFillResult{};
    r.floor = Mask(width_, height_, Mask::kObstacle);
    r.column_unknown.assign(static_cast<std::size_t>(width_), 0);

    // Taylor et al. 3.1 / 5.1: cheap cameras are dark in low light; brighten a dark frame by a
    // gain (all channels alike, so the seed's chromaticity is kept).
    const cv::Scalar mean = cv::mean(bgr);
    const double frame_grey = (mean[0] + mean[1] + mean[2]) / 3.0;
    const cv::Scalar raw_mean = cv::mean(bgr(patch_));
    const cv::Vec3d raw_patch(raw_mean[0], raw_mean[1], raw_mean[2]);
    if (frame_grey < config_.dark_mean)
        r.gain = std::min(config_.max_gain, config_.target_mean / std::max(frame_grey, 1e-3));
    // 5.1: "even with a floating range, the seed will not be matched if the image is almost
    // black": a patch this dark carries no colour to match, whatever the gain.
    if (grey_of(raw_patch) < config_.blind_mean) {
        flag_all_unknown(FloodStatus::kBlind);
        return r;
    }
    if (r.gain > 1.0)
        bgr.convertTo(work_, CV_8UC3, r.gain);
    else
        bgr.copyTo(work_);
    if (config_.blur_px > 1) cv::blur(work_, work_, {config_.blur_px, config_.blur_px});

    // 5.1: the seed colour comes from the floor patch in front of the robot, learned in the
    // first frames and then adapted slowly while the patch still matches it.
    const cv::Scalar pm = cv::mean(work_(patch_));
    const cv::Vec3d patch(pm[0], pm[1], pm[2]);
    if (learned_ < config_.learn_frames) {
        seed_ += (patch - seed_) / static_cast<double>(learned_ + 1);
        ++learned_;
    } else if (!patch_matches(patch)) {
        // Darker than the seed with the gain used up: the paper's unmatched, nearly black frame.
        const bool too_dark = r.gain >= config_.max_gain &&
                              grey_of(patch) < grey_of(seed_) / config_.seed_brightness_ratio;
        flag_all_unknown(too_dark ? FloodStatus::kBlind : FloodStatus::kNoFloorInFront);
        return r;
    } else {
        seed_ = (1.0 - config_.adapt_rate) * seed_ + config_.adapt_rate * patch;
    }

    // 5: the most significant edges, Canny with thresholds from this frame's gradient
    // statistics: a high quantile of the L1 magnitude, but never below a multiple of its
    // median (on a textured floor most pixels are texture, so the median is its level).
    cv::cvtColor(work_, grey_, cv::COLOR_BGR2GRAY);
    cv::Sobel(grey_, dx_, CV_16S, 1, 0, 3);
    cv::Sobel(grey_, dy_, CV_16S, 0, 1, 3);
    std::vector<int> hist(2048, 0), patch_hist(2048, 0), diff_hist(256, 0);
    for (int y = 0; y < height_; ++y) {
        const short* px = dx_.ptr<short>(y);
        const short* py = dy_.ptr<short>(y);
        for (int x = 0; x < width_; ++x) ++hist[std::min(2047, std::abs(px[x]) + std::abs(py[x]))];
    }
    // The floor's own texture: gradients and neighbour differences inside the patch.
    for (int y = patch_.y; y < patch_.y + patch_.height; ++y) {
        const short* px = dx_.ptr<short>(y);
        const short* py = dy_.ptr<short>(y);
        const std::uint8_t* g = grey_.ptr<std::uint8_t>(y);
        for (int x = patch_.x; x < patch_.x + patch_.width; ++x) {
            ++patch_hist[std::min(2047, std::abs(px[x]) + std::abs(py[x]))];
            if (x + 1 < width_) ++diff_hist[std::abs(int(g[x + 1]) - int(g[x]))];
        }
    }
    const long total = static_cast<long>(width_) * height_;
    const long patch_total = static_cast<long>(patch_.width) * patch_.height;
    r.canny_high =
        std::max({histogram_quantile(hist, total, config_.canny_high_quantile),
                  config_.canny_noise_factor * histogram_quantile(patch_hist, patch_total, 0.5),
                  config_.canny_min_high});
    const double patch_step = histogram_quantile(diff_hist, patch_total, 0.5);
    r.canny_low = config_.canny_low_ratio * r.canny_high;
    cv::Canny(dx_, dy_, edges_, r.canny_low, r.canny_high, false);
    r.edge_pixels = cv::countNonZero(edges_);
    if (config_.edge_dilate_px > 0) {
        const int k = 2 * config_.edge_dilate_px + 1;
        cv::dilate(edges_, edges_, cv::getStructuringElement(cv::MORPH_RECT, {k, k}));
    }

    // 5 / 5.1: flood fill with a floating range, the edges as its mask, from seed points of the
    // patch. The guard: rows above the horizon (minus a margin) are blocked, and a fill that
    // reaches above the horizon in a column has leaked there (the floor is never seen above
    // the horizon). A leaking fill is redone with half the range; a narrower attempt replaces
    // the wider one only when it halves the leaking columns and keeps half the area.
    cv::Mat best;
    int best_leaks = std::numeric_limits<int>::max(), best_area = -1;
    double range = std::max(config_.fill_range, config_.fill_range_factor * patch_step);
    for (int attempt = 0; attempt <= config_.leak_retries; ++attempt, range *= 0.5) {
        fill_mask_.create(height_ + 2, width_ + 2, CV_8UC1);
        fill_mask_.setTo(1);
        cv::Mat inner = fill_mask_(cv::Rect(1, 1, width_, height_));
        cv::min(edges_, 1, inner);
        for (int c = 0; c < width_; ++c) {
            const int open_from = std::max(0, horizon_[c] - config_.horizon_margin_px - 1);
            for (int y = 0; y < open_from; ++y) inner.at<std::uint8_t>(y, c) = 1;
        }
        const int flags = 4 | cv::FLOODFILL_MASK_ONLY | (255 << 8);
        for (int gy = 0; gy < 2; ++gy)
            for (int gx = 0; gx < config_.seed_grid; ++gx) {
                const cv::Point p(patch_.x + (2 * gx + 1) * patch_.width / (2 * config_.seed_grid),
                                  patch_.y + (2 * gy + 1) * patch_.height / 4);
                if (inner.at<std::uint8_t>(p) != 0) continue;  // on an edge or already filled
                cv::floodFill(work_, fill_mask_, p, cv::Scalar(), nullptr, cv::Scalar::all(range),
                              cv::Scalar::all(range), flags);
            }
        int leaks = 0;
        for (int c = 0; c < width_; ++c) {
            leaks += above_horizon(inner, c, 255);
        }
        cv::Mat filled;
        cv::compare(inner, 255, filled, cv::CMP_EQ);
        const int area = cv::countNonZero(filled);
        const bool area_leak = area > config_.max_area_fraction * below_horizon_pixels_;
        const int score = leaks + (area_leak ? width_ : 0);
        // A narrower fill is kept only when it halves the leak: it also finds less floor.
        if (best_area < 0 || (2 * score < best_leaks && 2 * area >= best_area)) {
            best_leaks = score;
            best_area = area;
            best = filled;
            r.retries = attempt;
            r.fill_range = range;
        }
        if (score == 0) break;
    }

    // The floor region: the outer contours of the fill with their holes closed (texture edges
    // inside the floor are not obstacles), grown by the edges' dilation so that the boundary
    // lies on the edge rather than beside it.
    // The floor goes on below the image to the robot: a virtual floor row under the columns
    // whose fill reaches the bottom rows makes texture specks on the bottom edge holes too
    // (a column whose bottom pixel is a speck would otherwise end at the bottom row). Columns
    // without floor near the bottom (an obstacle in front) get no virtual floor.
    padded_.create(height_ + 1, width_, CV_8UC1);
    best.copyTo(padded_(cv::Rect(0, 0, width_, height_)));
    const int near_rows = std::min(height_, kBottomRows);
    for (int c = 0; c < width_; ++c) {
        bool reaches = false;
        for (int y = height_ - near_rows; y < height_ && !reaches; ++y)
            reaches = best.at<std::uint8_t>(y, c) != 0;
        padded_.at<std::uint8_t>(height_, c) = reaches ? 255 : 0;
    }
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(padded_, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    padded_.setTo(0);
    cv::drawContours(padded_, contours, -1, cv::Scalar(255), cv::FILLED);
    cv::Mat floor = padded_(cv::Rect(0, 0, width_, height_)).clone();
    if (config_.edge_dilate_px > 0) {
        const int k = 2 * config_.edge_dilate_px + 1;
        cv::dilate(floor, floor, cv::getStructuringElement(cv::MORPH_RECT, {k, k}));
    }
    // The wall segments' contour: the outer contour of the final floor region, so that its
    // pixels are the top floor pixels, as the boundary rows are.
    contours.clear();
    cv::findContours(floor, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    std::size_t largest = 0;
    double largest_area = -1;
    for (std::size_t i = 0; i < contours.size(); ++i) {
        const double a = cv::contourArea(contours[i]);
        if (a > largest_area) largest_area = a, largest = i;
    }
    if (!contours.empty()) r.contour = std::move(contours[largest]);

    for (int y = 0; y < height_; ++y)
        std::copy_n(floor.ptr<std::uint8_t>(y), width_,
                    r.floor.data.begin() + static_cast<std::ptrdiff_t>(y) * width_);
    for (int c = 0; c < width_; ++c) {
        // The whole fill leaked (area guard), or this column's floor shows above the horizon
        // (a boundary there would be an infinite range, i.e. free space).
        const bool unknown = best_leaks >= width_ || above_horizon(floor, c, 255);
        if (!unknown) continue;
        r.column_unknown[c] = 1;
        ++r.unknown_columns;
        for (int y = 0; y < height_; ++y) r.floor.at(y, c) = Mask::kUnknown;
    }
    r.fill_area = best_area;
    if (r.unknown_columns > 0) r.status = FloodStatus::kLeak;
    if (r.edge_pixels == 0) r.status = FloodStatus::kNoEdges;
    to_full_resolution();
    return r;
}

void FloodFillFloor::classify(const cv::Mat& bgr, cv::Mat& probability) {
    const FloodFillResult& r = segment(bgr);
    probability.create(full_height_, full_width_, CV_32FC1);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (int y = 0; y < full_height_; ++y) {
        float* p = probability.ptr<float>(y);
        for (int x = 0; x < full_width_; ++x) {
            const std::uint8_t v = r.floor.at(y, x);
            p[x] = v == Mask::kTraversable ? 1.0f : v == Mask::kObstacle ? 0.0f : nan;
        }
    }
}

}  // namespace monoscan::segment
