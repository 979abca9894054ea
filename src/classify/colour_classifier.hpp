#pragma once
// Colour classifier of Maier et al. IV-B.2: per class a hue and a saturation histogram of the
// labelled pixels (HSV, so less sensitive to illumination), Gaussian-smoothed and normalised;
// with uniform P(t), P(h), P(s) and h, s independent, P(t | h, s) ~ P(h | t) P(s | t) (eq. 3),
// normalised over the two classes. Classification is a table look-up per pixel.

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "classify/traversability_classifier.hpp"
#include "core/mask.hpp"

namespace monoscan::classify {

struct ColourConfig {
    int hue_bins = 45;                  ///< over OpenCV's hue 0..179
    int sat_bins = 32;                  ///< over saturation 0..255
    double smoothing_sigma_bins = 1.0;  ///< Gaussian kernel on the histogram bins
    int min_pixels_per_class = 100;     ///< fewer labelled pixels of a class: cannot train
    void validate() const;              ///< throws std::invalid_argument naming the field
};

/// The outcome of training from one labelled frame.
struct TrainStatus {
    bool ok = false;
    std::string reason;  ///< why not (empty when ok)
};

class ColourClassifier : public PixelClassifier {
  public:
    explicit ColourClassifier(ColourConfig cfg = {});
    std::string name() const override { return "colour"; }
    /// Learns the histograms from a CV_8UC3 BGR frame and its labels. Not ok (and the previous
    /// model kept) when a class has fewer than min_pixels_per_class pixels.
    TrainStatus train(const cv::Mat& bgr, const Mask& labels);
    bool trained() const { return !table_.empty(); }
    void classify(const cv::Mat& bgr, cv::Mat& probability) override;
    /// Same from an 8-bit HSV frame (cv::COLOR_BGR2HSV), to share one conversion.
    void classify_hsv(const cv::Mat& hsv, cv::Mat& probability) const;
    /// P(traversable | hue bin, saturation bin), hue_bins x sat_bins (for model files).
    const cv::Mat& table() const { return table_; }
    void set_table(const cv::Mat& table);
    const ColourConfig& config() const { return cfg_; }

  private:
    ColourConfig cfg_;
    cv::Mat table_;  ///< CV_32FC1
};

}  // namespace monoscan::classify
