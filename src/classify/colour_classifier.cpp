#include "classify/colour_classifier.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "features/hs_histogram.hpp"

namespace monoscan::classify {

void ColourConfig::validate() const {
    if (hue_bins < 2 || hue_bins > 180) throw std::invalid_argument("hue_bins must be in [2, 180]");
    if (sat_bins < 2 || sat_bins > 256) throw std::invalid_argument("sat_bins must be in [2, 256]");
    if (!(smoothing_sigma_bins >= 0.0))
        throw std::invalid_argument("smoothing_sigma_bins must be >= 0");
    if (min_pixels_per_class < 1) throw std::invalid_argument("min_pixels_per_class must be >= 1");
}

ColourClassifier::ColourClassifier(ColourConfig cfg) : cfg_(cfg) { cfg_.validate(); }

namespace {
void check_colour_frame(const cv::Mat& bgr) {
    if (bgr.type() != CV_8UC3 || bgr.empty())
        throw std::invalid_argument("colour classifier: the frame must be CV_8UC3 BGR");
}
}  // namespace

TrainStatus ColourClassifier::train(const cv::Mat& bgr, const Mask& labels) {
    check_colour_frame(bgr);
    if (labels.width != bgr.cols || labels.height != bgr.rows)
        throw std::invalid_argument("colour classifier: labels differ in size from the frame");
    cv::Mat hsv;
    cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
    const cv::Mat label_mat(labels.height, labels.width, CV_8U,
                            const_cast<std::uint8_t*>(labels.data.data()));
    std::array<std::vector<double>, 2> ph, ps;  // [0] obstacle, [1] traversable
    for (int t = 0; t < 2; ++t) {
        const cv::Mat select = label_mat == (t ? Mask::kTraversable : Mask::kObstacle);
        const features::HsHistogram h =
            features::hs_histogram(hsv, select, cfg_.hue_bins, cfg_.sat_bins);
        if (h.pixels < cfg_.min_pixels_per_class)
            return {false, std::string("colour: only ") +
                               std::to_string(static_cast<long>(h.pixels)) +
                               (t ? " traversable" : " obstacle") + " pixels in the labels"};
        // Maier et al. IV-B.2: smooth the bins with a Gaussian kernel and normalise (hue is
        // circular, saturation is not).
        ph[static_cast<std::size_t>(t)] =
            features::smooth_normalise(h.hue, cfg_.smoothing_sigma_bins, true);
        ps[static_cast<std::size_t>(t)] =
            features::smooth_normalise(h.saturation, cfg_.smoothing_sigma_bins, false);
    }
    cv::Mat table(cfg_.hue_bins, cfg_.sat_bins, CV_32F);
    for (int hb = 0; hb < cfg_.hue_bins; ++hb)
        for (int sb = 0; sb < cfg_.sat_bins; ++sb) {
            // Eq. (3): P(t | h, s) ~ P(h | t) P(s | t), normalised over t.
            const double trav =
                ph[1][static_cast<std::size_t>(hb)] * ps[1][static_cast<std::size_t>(sb)];
            const double obst =
                ph[0][static_cast<std::size_t>(hb)] * ps[0][static_cast<std::size_t>(sb)];
            table.at<float>(hb, sb) =
                trav + obst > 1e-12 ? static_cast<float>(trav / (trav + obst)) : 0.5f;
        }
    table_ = table;
    return {true, ""};
}

void ColourClassifier::set_table(const cv::Mat& table) {
    if (table.type() != CV_32FC1 || table.rows != cfg_.hue_bins || table.cols != cfg_.sat_bins)
        throw std::invalid_argument(
            "colour classifier: table must be hue_bins x sat_bins CV_32FC1");
    table_ = table.clone();
}

void ColourClassifier::classify(const cv::Mat& bgr, cv::Mat& probability) {
    check_colour_frame(bgr);
    cv::Mat hsv;
    cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
    classify_hsv(hsv, probability);
}

void ColourClassifier::classify_hsv(const cv::Mat& hsv, cv::Mat& probability) const {
    if (!trained()) throw std::invalid_argument("colour classifier: not trained");
    if (hsv.type() != CV_8UC3)
        throw std::invalid_argument("colour classifier: hsv must be CV_8UC3");
    probability.create(hsv.size(), CV_32F);
    for (int v = 0; v < hsv.rows; ++v) {
        const auto* px = hsv.ptr<cv::Vec3b>(v);
        auto* out = probability.ptr<float>(v);
        for (int u = 0; u < hsv.cols; ++u)
            out[u] =
                table_.at<float>(features::hue_bin(std::min<int>(px[u][0], 179), cfg_.hue_bins),
                                 features::sat_bin(px[u][1], cfg_.sat_bins));
    }
}

}  // namespace monoscan::classify
