#pragma once
// The nearest-neighbour ratio classifier of PixelLaser 2.3. Two exact k-d trees, one per
// class, hold the training patches' feature vectors (nanoflann's tree and search, with leaves
// scanned 4 points per SIMD step; the distances are the same floats). For a patch P, d_trav is the
// mean Euclidean distance from P to its N nearest traversable samples and d_untrav the same for the
// untraversable samples; the traversability score is d_untrav / d_trav.
//
// Direction of the ratio: the paper writes "the ratio of d_trav/d_untrav" and then "patches
// whose traversability score is lower than a threshold of 0.8 are considered untraversable".
// Taken literally, a patch close to the traversable samples (small d_trav) gets a *low* score
// and would be called untraversable, which contradicts the name "traversability score". We
// keep the paper's semantics (a traversability score, low = obstacle, threshold 0.8) and so
// compute it as d_untrav / d_trav: traversable when d_untrav >= 0.8 d_trav, i.e. the patch may
// be up to 1 / 0.8 = 1.25 times farther from the floor samples than from the obstacle samples
// and still count as floor. That bias toward "floor" suits a bottom-up search, which stops at
// the first untraversable patch: a false obstacle shortens the scan.
//
// Standardisation: the paper is silent on feature scaling; its six features have very
// different scales (colour means ~100, variances ~1000, kurtosis ~3), so plain Euclidean
// distance would be dominated by the variances. The classifier therefore standardises every
// dimension with the mean and standard deviation of the pooled training samples (z-scores).
//
// Thread-safety: const methods may run concurrently.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "classify/traversability_classifier.hpp"

namespace monoscan::classify {

struct KnnConfig {
    int neighbors = 10;       ///< N nearest neighbours per class (PixelLaser Fig. 1 shows 10)
    double threshold = 0.8;   ///< score below this = untraversable (PixelLaser 2.3)
    bool standardize = true;  ///< z-score features with the training set's mean / std
    void validate() const;    ///< throws std::invalid_argument naming the field
};

/// Per-dimension affine map x -> (x - mean) / scale.
struct Standardization {
    std::vector<double> mean;
    std::vector<double> scale;  ///< > 0
    /// Mean and standard deviation of the pooled rows (scale 1 where the deviation is ~0).
    static Standardization fit(const std::vector<float>& a, const std::vector<float>& b, int dims);
    static Standardization identity(int dims);
    void apply(const float* in, float* out) const;
    int dims() const { return static_cast<int>(mean.size()); }
};

/// d_trav, d_untrav and the score for one query (for tests and visualisation).
struct KnnScore {
    double d_trav = 0.0;
    double d_untrav = 0.0;
    double score = 0.0;  ///< d_untrav / d_trav (+inf when d_trav = 0 < d_untrav; 1 when both 0)
};

class KnnRatioClassifier;
namespace knn_detail {
struct ReferenceScan;
}

/// Floor samples of the frame being searched, beyond the paper (docs/pixellaser.md, "Floor
/// references"): traversable() and score() given them take d_trav over the training floor
/// samples and these together, exactly as if they were in the floor tree. Made by
/// KnnRatioClassifier::set_floor_references, standardised as its training samples; the buffer
/// is reused from frame to frame.
class FloorReferences {
  public:
    std::size_t size() const { return count_; }
    bool empty() const { return count_ == 0; }

  private:
    friend class KnnRatioClassifier;
    friend struct knn_detail::ReferenceScan;
    // Blocks of up to kBlockLanes references near each other (split at the median of the
    // widest dimension, as a k-d tree's leaves), each with its bounding box, so that a query
    // skips a block that cannot hold a point nearer than its current N-th; every point that
    // could enter the result is still offered. (32 took fewer instructions than 8, 16 or 64.)
    static constexpr std::size_t kBlockLanes = 32;
    std::vector<float> values_;  // blocks in turn, each dimension-major, +inf padding
    std::vector<float> boxes_;   // per block: dims lows, then dims highs
    std::vector<std::size_t> block_begin_, block_lanes_;  // per block: first value, lanes
    std::vector<float> standardised_;                     // scratch: row-major
    std::vector<std::size_t> order_;                      // scratch of the split
    std::size_t count_ = 0;
};

/// The first PatchClassifier: score() is the ratio d_untrav / d_trav, decision_threshold() the
/// config's threshold. `final`, so calls through the concrete type stay direct on the hot path.
class KnnRatioClassifier final : public PatchClassifier {
  public:
    /// `traversable` and `untraversable` are row-major samples with `dims` floats per row, in
    /// raw (unstandardised) feature units. Throws std::invalid_argument when dims < 1, a
    /// matrix's size is not a multiple of dims, or a class is empty. A class with fewer samples
    /// than config.neighbors uses all of them (the mean over what there is).
    KnnRatioClassifier(const std::vector<float>& traversable,
                       const std::vector<float>& untraversable, int dims,
                       const KnnConfig& config = {});
    /// Same, with a given standardisation (e.g. read from a model file).
    KnnRatioClassifier(const std::vector<float>& traversable,
                       const std::vector<float>& untraversable, int dims, const KnnConfig& config,
                       Standardization standardization);
    ~KnnRatioClassifier() override;
    KnnRatioClassifier(KnnRatioClassifier&&) noexcept;
    KnnRatioClassifier& operator=(KnnRatioClassifier&&) noexcept;

    /// PixelLaser 2.3 traversability score of a raw feature vector (dims() floats).
    double score(const float* features) const override;
    KnnScore score_details(const float* features) const;
    /// score >= threshold, decided exactly from bounds in most cases: an upper bound of d_trav
    /// from the floor tree's first leaf and the obstacle samples within a radius around the
    /// d_untrav at which the decision flips prove most floor patches; otherwise d_untrav
    /// exactly, then the floor query only within a radius around the d_trav at which the
    /// decision flips, stopping as soon as its partial result decides.
    bool traversable(const float* features) const override;

    /// The same three with the frame's floor references joining the floor samples (with none,
    /// the same as without).
    double score(const float* features, const FloorReferences& references) const;
    KnnScore score_details(const float* features, const FloorReferences& references) const;
    bool traversable(const float* features, const FloorReferences& references) const;
    /// score(features) >= threshold, decided as traversable() decides (exact, from bounds):
    /// the floor references' admission test, far cheaper than the exact score.
    bool score_at_least(const float* features, double threshold) const;
    /// score(features, references) >= threshold, decided the same way.
    bool score_at_least(const float* features, const FloorReferences& references,
                        double threshold) const;
    /// Standardises `rows` raw feature vectors (dims() floats each) into `out`, replacing what
    /// it held. Throws std::invalid_argument on a non-finite value.
    void set_floor_references(const float* raw, std::size_t rows, FloorReferences& out) const;

    int dims() const override;
    double decision_threshold() const override;
    const KnnConfig& config() const;
    const Standardization& standardization() const;
    std::size_t traversable_count() const;
    std::size_t untraversable_count() const;

  private:
    // traversable() at any threshold.
    bool decide(const float* features, const FloorReferences& references, double threshold) const;
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// Brute-force reference of the same score (tests): exact N nearest by sorting all distances.
KnnScore brute_force_knn_score(const std::vector<float>& traversable,
                               const std::vector<float>& untraversable, int dims,
                               const KnnConfig& config, const Standardization& standardization,
                               const float* features);

}  // namespace monoscan::classify
