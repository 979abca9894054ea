#pragma once
// The two seams every traversability method plugs into.
//
// PatchClassifier: decides one patch from its feature vector. The bottom-up column search
// (segment/column_search) and the feature study ask it, patch by patch, as PixelLaser 2.3-2.4
// do; the kNN ratio classifier is its first implementation.
//
// PixelClassifier: turns a whole frame into a traversability image, P(traversable) per pixel.
// Methods that label every pixel (colour histograms, DCT texture + SVM, their fusion with
// relaxation labelling, flood-fill floor segmentation, autoencoder clusters) implement it; the
// boundary per column then comes from segment::boundary_from_probability and the scan from
// scan::boundary_to_scan, exactly as for PixelLaser's boundary.
//
// Per-frame adaptation (a classifier that learns from the floor in front of the robot, or
// adapts its seed colour) happens inside classify(): it is not const.

#include <string>

#include <opencv2/core.hpp>

namespace monoscan::classify {

class PatchClassifier {
  public:
    virtual ~PatchClassifier() = default;
    /// Length of the feature vector the classifier takes.
    virtual int dims() const = 0;
    /// A score that grows with traversability; traversable when >= decision_threshold().
    virtual double score(const float* features) const = 0;
    virtual double decision_threshold() const = 0;
    /// score(features) >= decision_threshold(); implementations may decide it faster.
    virtual bool traversable(const float* features) const {
        return score(features) >= decision_threshold();
    }
};

class PixelClassifier {
  public:
    virtual ~PixelClassifier() = default;
    /// Short name for logs and model files ("colour", "texture", "fused", "flood", ...).
    virtual std::string name() const = 0;
    /// P(traversable) per pixel of a CV_8UC3 BGR frame into `probability` (CV_32FC1, same
    /// size, values in [0, 1]; NaN = unknown, e.g. a blind frame or a pixel no patch covers).
    /// Throws std::invalid_argument on an image of the wrong type or size.
    virtual void classify(const cv::Mat& bgr, cv::Mat& probability) = 0;
};

}  // namespace monoscan::classify
