#include "classify/knn_classifier.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include "classify/knn_search.hpp"

namespace monoscan::classify {

namespace knn_detail {

KnnScore make_score(double d_trav, double d_untrav) {
    KnnScore s;
    s.d_trav = d_trav;
    s.d_untrav = d_untrav;
    // PixelLaser 2.3: traversability score; d_untrav / d_trav (see the header for the direction).
    if (d_trav > 0.0) {
        s.score = d_untrav / d_trav;
    } else {
        s.score = d_untrav > 0.0 ? std::numeric_limits<double>::infinity() : 1.0;
    }
    return s;
}

void check_samples(const std::vector<float>& a, const std::vector<float>& b, int dims) {
    if (dims < 1 || dims > kMaxDims) {
        throw std::invalid_argument("knn classifier: dims must be in 1.." +
                                    std::to_string(kMaxDims));
    }
    const auto d = static_cast<std::size_t>(dims);
    if (a.size() % d != 0 || b.size() % d != 0) {
        throw std::invalid_argument("knn classifier: sample matrix size is not a multiple of dims");
    }
    if (a.empty()) throw std::invalid_argument("knn classifier: no traversable training samples");
    if (b.empty()) throw std::invalid_argument("knn classifier: no untraversable training samples");
    for (const float v : a) {
        if (!std::isfinite(v)) throw std::invalid_argument("knn classifier: non-finite sample");
    }
    for (const float v : b) {
        if (!std::isfinite(v)) throw std::invalid_argument("knn classifier: non-finite sample");
    }
}

}  // namespace knn_detail

using namespace knn_detail;

// The standardisation is fitted on the pooled training samples (the paper is silent on
// scaling; see the header).
static Standardization initial_standardization(const std::vector<float>& a,
                                               const std::vector<float>& b, int dims,
                                               const KnnConfig& config) {
    check_samples(a, b, dims);
    return config.standardize ? Standardization::fit(a, b, dims) : Standardization::identity(dims);
}

void KnnConfig::validate() const {
    if (neighbors < 1 || neighbors > kMaxNeighbors) {
        throw std::invalid_argument("knn.neighbors must be in 1.." + std::to_string(kMaxNeighbors));
    }
    if (!(threshold > 0.0) || !std::isfinite(threshold)) {
        throw std::invalid_argument("knn.threshold must be a positive number");
    }
}

Standardization Standardization::fit(const std::vector<float>& a, const std::vector<float>& b,
                                     int dims) {
    Standardization s = identity(dims);
    const auto d = static_cast<std::size_t>(dims);
    const std::size_t n = (a.size() + b.size()) / d;
    if (n == 0) return s;
    std::vector<double> sum(d, 0.0), sum2(d, 0.0);
    for (const auto* m : {&a, &b}) {
        for (std::size_t i = 0; i < m->size(); ++i) sum[i % d] += (*m)[i];
    }
    for (std::size_t k = 0; k < d; ++k) s.mean[k] = sum[k] / static_cast<double>(n);
    for (const auto* m : {&a, &b}) {
        for (std::size_t i = 0; i < m->size(); ++i) {
            const double dv = (*m)[i] - s.mean[i % d];
            sum2[i % d] += dv * dv;
        }
    }
    for (std::size_t k = 0; k < d; ++k) {
        const double sd = std::sqrt(sum2[k] / static_cast<double>(n));
        s.scale[k] = sd > 1e-12 * (1.0 + std::abs(s.mean[k])) ? sd : 1.0;
    }
    return s;
}

Standardization Standardization::identity(int dims) {
    Standardization s;
    s.mean.assign(static_cast<std::size_t>(dims), 0.0);
    s.scale.assign(static_cast<std::size_t>(dims), 1.0);
    return s;
}

void Standardization::apply(const float* in, float* out) const {
    for (std::size_t k = 0; k < mean.size(); ++k) {
        out[k] = static_cast<float>((in[k] - mean[k]) / scale[k]);
    }
}

struct KnnRatioClassifier::Impl {
    KnnConfig config;
    Standardization standardization;
    int dims = 0;
    Samples trav, untrav;  // standardised
    std::unique_ptr<KdTree> trav_tree, untrav_tree;
    // N, or the class size when a class has fewer samples (the mean over what there is).
    std::size_t trav_neighbors = 0, untrav_neighbors = 0;
};

KnnRatioClassifier::KnnRatioClassifier(const std::vector<float>& traversable,
                                       const std::vector<float>& untraversable, int dims,
                                       const KnnConfig& config)
    : KnnRatioClassifier(traversable, untraversable, dims, config,
                         initial_standardization(traversable, untraversable, dims, config)) {}

KnnRatioClassifier::KnnRatioClassifier(const std::vector<float>& traversable,
                                       const std::vector<float>& untraversable, int dims,
                                       const KnnConfig& config, Standardization standardization)
    : impl_(std::make_unique<Impl>()) {
    config.validate();
    check_samples(traversable, untraversable, dims);
    if (standardization.dims() != dims ||
        standardization.scale.size() != standardization.mean.size()) {
        throw std::invalid_argument("knn classifier: standardisation has the wrong dimension");
    }
    for (const double s : standardization.scale) {
        if (!(s > 0.0) || !std::isfinite(s)) {
            throw std::invalid_argument("knn classifier: standardisation scale must be positive");
        }
    }
    impl_->config = config;
    impl_->standardization = std::move(standardization);
    impl_->dims = dims;
    const auto standardize = [&](const std::vector<float>& raw, Samples& out) {
        out.dims = dims;
        out.data.resize(raw.size());
        for (std::size_t i = 0; i < raw.size(); i += static_cast<std::size_t>(dims)) {
            impl_->standardization.apply(raw.data() + i, out.data.data() + i);
        }
    };
    standardize(traversable, impl_->trav);
    standardize(untraversable, impl_->untrav);
    const auto n = static_cast<std::size_t>(config.neighbors);
    impl_->trav_neighbors = std::min(n, impl_->trav.kdtree_get_point_count());
    impl_->untrav_neighbors = std::min(n, impl_->untrav.kdtree_get_point_count());
    impl_->trav_tree = std::make_unique<KdTree>(impl_->trav, kLeafSize);
    impl_->untrav_tree = std::make_unique<KdTree>(impl_->untrav, kLeafSize);
}

KnnRatioClassifier::~KnnRatioClassifier() = default;
KnnRatioClassifier::KnnRatioClassifier(KnnRatioClassifier&&) noexcept = default;
KnnRatioClassifier& KnnRatioClassifier::operator=(KnnRatioClassifier&&) noexcept = default;

namespace {
const FloorReferences kNoReferences;

// Squared distance from the query to a block's box, summed over the dimensions in order in float
// as scan_block sums a point's: never more than the distance scan_block gives any point inside
// (each term's difference is no larger, and the rounding is monotone), so a block whose box
// distance is not below the result's worst distance holds no point the result would take.
template <int Dim>
inline float box_distance(const float* low, const float* high, int dims_at_run_time,
                          const Query& query) {
    const int dims = Dim > 0 ? Dim : dims_at_run_time;
    float sum = 0.0f;
    for (int d = 0; d < dims; ++d) {
        const float x = query.x[d];
        const float diff = x < low[d] ? low[d] - x : (x > high[d] ? x - high[d] : 0.0f);
        sum += diff * diff;
    }
    return sum;
}

}  // namespace

// Offers `result` the frame's floor references; false when the result's stop rule ended the
// search. When they are offered does not change a result (the N nearest of the training floor
// samples and the references together), only the work: before the floor tree they tighten its
// pruning, after a probe's leaf fewer of them are inserted, and blocks farther than the
// result's N-th are skipped.
struct knn_detail::ReferenceScan {
    template <int Dim, class Result>
    static bool offer(const FloorReferences& refs, int dims, const Query& query, Result& result) {
        const auto box_values = 2 * static_cast<std::size_t>(dims);
        for (std::size_t k = 0; k < refs.block_begin_.size(); ++k) {
            const float* box = refs.boxes_.data() + k * box_values;
            if (!(box_distance<Dim>(box, box + dims, dims, query) < result.worstDist())) continue;
            if (!scan_block<Dim>(refs.values_.data() + refs.block_begin_[k], refs.block_lanes_[k],
                                 dims, query, result))
                return false;
        }
        return true;
    }
};

namespace {

template <class Result>
bool offer_references(const FloorReferences& refs, int dims, const Query& query, Result& result) {
    if (refs.empty()) return true;
    return dims == 6 ? ReferenceScan::offer<6>(refs, dims, query, result)
                     : ReferenceScan::offer<0>(refs, dims, query, result);
}
}  // namespace

KnnScore KnnRatioClassifier::score_details(const float* features) const {
    return score_details(features, kNoReferences);
}

double KnnRatioClassifier::score(const float* features) const {
    return score_details(features, kNoReferences).score;
}

bool KnnRatioClassifier::traversable(const float* features) const {
    return traversable(features, kNoReferences);
}

double KnnRatioClassifier::score(const float* features, const FloorReferences& references) const {
    return score_details(features, references).score;
}

void KnnRatioClassifier::set_floor_references(const float* raw, std::size_t rows,
                                              FloorReferences& out) const {
    const auto dims = static_cast<std::size_t>(impl_->dims);
    for (std::size_t i = 0; i < rows * dims; ++i) {
        if (!std::isfinite(raw[i]))
            throw std::invalid_argument("knn classifier: non-finite floor reference");
    }
    out.count_ = rows;
    std::vector<float>& z = out.standardised_;  // row-major
    z.resize(rows * dims);
    for (std::size_t i = 0; i < rows; ++i)
        impl_->standardization.apply(raw + i * dims, z.data() + i * dims);
    out.values_.clear();
    out.boxes_.clear();
    out.block_begin_.clear();
    out.block_lanes_.clear();
    constexpr float kInf = std::numeric_limits<float>::infinity();
    // A block: order_[begin, end) dimension-major, and its box.
    const auto add_block = [&](std::size_t begin, std::size_t end) {
        const std::size_t lanes = (end - begin + 3) / 4 * 4, at = out.values_.size();
        const std::size_t box = out.boxes_.size();
        out.block_begin_.push_back(at);
        out.block_lanes_.push_back(lanes);
        out.values_.resize(at + lanes * dims, kInf);
        out.boxes_.resize(box + 2 * dims);
        for (std::size_t d = 0; d < dims; ++d) {
            float low = kInf, high = -kInf;
            for (std::size_t i = begin; i < end; ++i) {
                const float v = z[out.order_[i] * dims + d];
                out.values_[at + d * lanes + (i - begin)] = v;
                low = std::min(low, v);
                high = std::max(high, v);
            }
            out.boxes_[box + d] = low;
            out.boxes_[box + dims + d] = high;
        }
    };
    // Split at the median of the widest dimension until a part fits a block; the left part
    // takes whole blocks, so only the last block is partial.
    constexpr std::size_t kBlock = FloorReferences::kBlockLanes;
    const auto split = [&](auto&& self, std::size_t begin, std::size_t end) -> void {
        if (end - begin <= kBlock) {
            if (end > begin) add_block(begin, end);
            return;
        }
        std::size_t widest = 0;
        float widest_spread = -1.0f;
        for (std::size_t d = 0; d < dims; ++d) {
            float low = kInf, high = -kInf;
            for (std::size_t i = begin; i < end; ++i) {
                low = std::min(low, z[out.order_[i] * dims + d]);
                high = std::max(high, z[out.order_[i] * dims + d]);
            }
            if (high - low > widest_spread) {
                widest_spread = high - low;
                widest = d;
            }
        }
        const std::size_t mid = begin + (end - begin + 2 * kBlock - 1) / (2 * kBlock) * kBlock;
        const auto at = [&](std::size_t i) {
            return out.order_.begin() + static_cast<std::ptrdiff_t>(i);
        };
        std::nth_element(at(begin), at(mid), at(end), [&](std::size_t a, std::size_t b) {
            return z[a * dims + widest] < z[b * dims + widest];
        });
        self(self, begin, mid);
        self(self, mid, end);
    };
    out.order_.resize(rows);
    std::iota(out.order_.begin(), out.order_.end(), std::size_t{0});
    split(split, 0, rows);
}

KnnScore KnnRatioClassifier::score_details(const float* features,
                                           const FloorReferences& references) const {
    std::array<float, kMaxDims> q;  // the first dims() are set
    impl_->standardization.apply(features, q.data());
    const Query query(q.data(), impl_->dims);
    NearestSet trav(
        std::min<std::size_t>(static_cast<std::size_t>(impl_->config.neighbors),
                              impl_->trav.kdtree_get_point_count() + references.size()));
    offer_references(references, impl_->dims, query, trav);
    find_nearest(*impl_->trav_tree, q.data(), trav);
    const double d_untrav =
        mean_knn_distance(*impl_->untrav_tree, q.data(), impl_->untrav_neighbors);
    return make_score(trav.mean_distance(), d_untrav);
}

bool KnnRatioClassifier::traversable(const float* features,
                                     const FloorReferences& references) const {
    return decide(features, references, impl_->config.threshold);
}

bool KnnRatioClassifier::score_at_least(const float* features, double threshold) const {
    return score_at_least(features, kNoReferences, threshold);
}

bool KnnRatioClassifier::score_at_least(const float* features, const FloorReferences& references,
                                        double threshold) const {
    if (!(threshold > 0.0)) return true;  // every score is >= 0
    return decide(features, references, threshold);
}

bool KnnRatioClassifier::decide(const float* features, const FloorReferences& references,
                                double threshold) const {
    std::array<float, kMaxDims> q;  // the first dims() are set
    impl_->standardization.apply(features, q.data());
    // PixelLaser 2.3: scores below the threshold are untraversable.
    const auto floor_for = [threshold](double d_trav, double d_untrav) {
        return make_score(d_trav, d_untrav).score >= threshold;
    };
    // The frame's floor references join the floor samples: every floor query is offered them
    // (a no-op without references).
    const Query query(q.data(), impl_->dims);
    const std::size_t trav_neighbors =
        std::min<std::size_t>(static_cast<std::size_t>(impl_->config.neighbors),
                              impl_->trav.kdtree_get_point_count() + references.size());
    const auto offer = [&](NearestSet& set) {
        return offer_references(references, impl_->dims, query, set);
    };
    // Most patches of a bottom-up search are floor, far from every obstacle sample, where a full
    // obstacle query is the expensive part. So first a probe: an upper bound of d_trav from the
    // first leaves of the floor tree, then the obstacle samples only within a radius just
    // beyond the d_untrav at which that bound passes; few or none lie inside, and the lower
    // bound of d_untrav they give (see NearestSet) proves floor. (Exact: the score falls as
    // d_trav grows and rises with d_untrav.) When it does not, all N inside make d_untrav exact.
    double d_untrav = -1.0;  // < 0: not known yet
    NearestSet probe(trav_neighbors);
    find_nearest(*impl_->trav_tree, q.data(), probe, kProbeLeaves);
    offer(probe);  // after the leaf: its points make most references no nearer (fewer inserts)
    if (probe.full()) {
        const double upper_trav = probe.mean_distance();
        const double radius = kProbeRadius * threshold * upper_trav;
        NearestSet near(impl_->untrav_neighbors);
        near.set_cap(static_cast<float>(
            std::min(radius * radius, double{std::numeric_limits<float>::max()})));
        find_nearest(*impl_->untrav_tree, q.data(), near);
        if (near.full()) {
            d_untrav = near.mean_distance();
        } else if (floor_for(upper_trav, near.lower_bound())) {
            return true;
        }
    }
    // Otherwise the obstacle query in full, then the floor query only as far as the decision
    // needs (see NearestSet). An upper bound of d_trav that passes proves floor, a lower bound
    // that fails proves an obstacle.
    if (d_untrav < 0.0) {
        d_untrav = mean_knn_distance(*impl_->untrav_tree, q.data(), impl_->untrav_neighbors);
    }
    const auto upper_decides = [&](double upper) { return floor_for(upper, d_untrav); };
    NearestSet trav(trav_neighbors);
    trav.set_stop(upper_decides);
    // Search only within kCapFactor times the d_trav at which the decision flips.
    const double cap = kCapFactor * d_untrav / threshold;
    trav.set_cap(
        static_cast<float>(std::min(cap * cap, double{std::numeric_limits<float>::max()})));
    if (!offer(trav)) return true;  // the references alone decided: stopped on an upper bound
    find_nearest(*impl_->trav_tree, q.data(), trav);
    if (trav.stopped()) return true;
    if (trav.full()) return floor_for(trav.mean_distance(), d_untrav);  // exact
    if (!floor_for(trav.lower_bound(), d_untrav)) return false;
    NearestSet exact(trav_neighbors);
    offer(exact);
    find_nearest(*impl_->trav_tree, q.data(), exact);
    return floor_for(exact.mean_distance(), d_untrav);
}

int KnnRatioClassifier::dims() const { return impl_->dims; }
double KnnRatioClassifier::decision_threshold() const { return impl_->config.threshold; }
const KnnConfig& KnnRatioClassifier::config() const { return impl_->config; }
const Standardization& KnnRatioClassifier::standardization() const {
    return impl_->standardization;
}
std::size_t KnnRatioClassifier::traversable_count() const {
    return impl_->trav.kdtree_get_point_count();
}
std::size_t KnnRatioClassifier::untraversable_count() const {
    return impl_->untrav.kdtree_get_point_count();
}

KnnScore brute_force_knn_score(const std::vector<float>& traversable,
                               const std::vector<float>& untraversable, int dims,
                               const KnnConfig& config, const Standardization& standardization,
                               const float* features) {
    check_samples(traversable, untraversable, dims);
    std::vector<float> q(static_cast<std::size_t>(dims)), s(static_cast<std::size_t>(dims));
    standardization.apply(features, q.data());
    const auto mean_nearest = [&](const std::vector<float>& m) {
        std::vector<double> dist;
        for (std::size_t i = 0; i < m.size(); i += static_cast<std::size_t>(dims)) {
            standardization.apply(m.data() + i, s.data());
            double d2 = 0.0;
            for (int k = 0; k < dims; ++k) d2 += (double(s[k]) - q[k]) * (double(s[k]) - q[k]);
            dist.push_back(std::sqrt(d2));
        }
        std::sort(dist.begin(), dist.end());
        const std::size_t n = std::min<std::size_t>(dist.size(), config.neighbors);
        double sum = 0.0;
        for (std::size_t i = 0; i < n; ++i) sum += dist[i];
        return sum / static_cast<double>(n);
    };
    return make_score(mean_nearest(traversable), mean_nearest(untraversable));
}

}  // namespace monoscan::classify
