#pragma once
// A trained self-supervised model (Maier et al. IV-B, IV-C) used as `monoscan scan` uses a
// PixelLaser model: each frame is classified into the traversability image I_p, I_p becomes a
// boundary per beam column (segment::boundary_from_probability) and a RangeScan
// (scan::boundary_to_scan). The online runner (selfsup_online) makes its scans the same way.

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "classify/fusion.hpp"
#include "classify/pixel_confusion.hpp"
#include "core/camera_model.hpp"
#include "core/mask.hpp"
#include "core/range_scan.hpp"
#include "scan/boundary_to_scan.hpp"

namespace monoscan::pipeline {

/// Which of the model's pictures is I_p (Table I compares all three).
enum class SelfSupOutput { kColour, kTexture, kFused };
const char* to_string(SelfSupOutput output);
/// "colour", "texture" or "fused"; throws std::invalid_argument otherwise.
SelfSupOutput parse_selfsup_output(const std::string& text);

struct SelfSupScan {
    std::vector<int> columns;  ///< image column per beam
    std::vector<float> rows;   ///< boundary row per beam (NaN: none)
    RangeScan scan;
};

/// I_p (CV_32FC1, NaN = unknown) -> boundary rows and a RangeScan over `layout`. A column whose
/// first non-floor pixel is unknown has no boundary, and nothing says it is free either: its
/// beam is NaN, never +inf.
SelfSupScan scan_from_probability(const cv::Mat& probability, const scan::BeamLayout& layout,
                                  const CameraModel& camera, const scan::ScanConfig& config,
                                  double stamp);

class SelfSupScanner {
  public:
    /// `model` must be trained; `beams` as scan::beam_columns (0 = every column). Throws
    /// std::invalid_argument on an untrained model, a model of another image size, or a bad
    /// scan config.
    SelfSupScanner(const classify::FusedModelParts& model, const classify::FusedConfig& config,
                   SelfSupOutput output, const CameraModel& camera,
                   const scan::ScanConfig& scan_config, int beams);
    struct Result {
        classify::FusedOutput images;  ///< every stage's picture
        cv::Mat probability;           ///< I_p: the chosen stage
        SelfSupScan scan;
    };
    /// Classifies one CV_8UC3 BGR frame of the camera's size.
    Result scan(const cv::Mat& bgr, double stamp);
    const scan::BeamLayout& layout() const { return layout_; }

  private:
    classify::FusedClassifier model_;
    SelfSupOutput output_;
    CameraModel camera_;
    scan::ScanConfig scan_config_;
    scan::BeamLayout layout_;
};

/// Per-pixel Table I scores of every stage and of the chosen output against truth masks.
struct SelfSupPixelScores {
    classify::PixelConfusion colour, texture, mean, combined, output;
    void add_stages(const classify::FusedOutput& images, const Mask& truth);  ///< not `output`
    void add(const SelfSupScanner::Result& r, const Mask& truth);
};

}  // namespace monoscan::pipeline
