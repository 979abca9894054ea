#include "classify/knn_classifier.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include <nanoflann.hpp>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace monoscan::classify {

// A named namespace, not an anonymous one: KnnRatioClassifier::Impl holds these types, and a
// class with external linkage must not have members of internal-linkage types.
namespace knn_detail {

constexpr int kMaxNeighbors = 128;
constexpr int kMaxDims = 64;
// traversable(): the floor query's search radius as a multiple of the d_trav at which the
// decision flips. Smaller prunes more but proves less; of 1.0-3.0 on simulated lab frames
// (instruction counts of whole scans), 1.1-1.25 were the cheapest.
constexpr double kCapFactor = 1.25;
// Points per k-d tree leaf.
constexpr int kLeafSize = 16;
// traversable()'s probe: leaves of the floor tree for the upper bound of d_trav, and the
// obstacle search radius as a multiple of the d_untrav at which that bound passes.
constexpr int kProbeLeaves = 1;
constexpr double kProbeRadius = 1.05;

// Row-major float samples.
struct Samples {
    std::vector<float> data;
    int dims = 0;
    std::size_t kdtree_get_point_count() const {
        return data.size() / static_cast<std::size_t>(dims);
    }
    float kdtree_get_pt(std::size_t i, std::size_t d) const {
        return data[i * static_cast<std::size_t>(dims) + d];
    }
    template <class Box>
    bool kdtree_get_bbox(Box& /*box*/) const {
        return false;  // nanoflann computes it
    }
};

// A query point, with each coordinate in every lane of an SSE2 vector for the block scans.
struct Query {
    Query(const float* point, int dims) : x(point) {
#if defined(__SSE2__)
        for (int d = 0; d < dims; ++d) b[d] = _mm_set1_ps(point[d]);
#else
        (void)dims;
#endif
    }
    const float* x = nullptr;
    mutable int leaves_left = -1;  // leaf budget of a tree search; < 0: none
#if defined(__SSE2__)
    __m128 b[kMaxDims];  // x[d] in every lane
#endif
};

// Offers result the points of a dimension-major block (`lanes` values per dimension, padded
// with +inf, which is never nearer than anything) closer than its worst distance, 4 squared
// distances per SIMD step, each summed over the dimensions in order in float as nanoflann's
// L2_Simple_Adaptor does. Dim > 0: the dimension as a constant (== dims), 0: dims at run time.
// Returns false when result.addPoint ends the search.
template <int Dim, class Result>
#if defined(__GNUC__)
__attribute__((always_inline))  // into scan_leaf and the references' scan (no call per leaf)
#endif
inline bool
scan_block(const float* v, std::size_t lanes, int dims_at_run_time, const Query& query,
           Result& result) {
    const int dims = Dim > 0 ? Dim : dims_at_run_time;
    alignas(16) float d2[4];
    for (std::size_t i = 0; i < lanes; i += 4) {
#if defined(__SSE2__)
        __m128 diff = _mm_sub_ps(query.b[0], _mm_loadu_ps(v + i));
        __m128 acc = _mm_mul_ps(diff, diff);
        for (int d = 1; d < dims; ++d) {
            diff =
                _mm_sub_ps(query.b[d], _mm_loadu_ps(v + static_cast<std::size_t>(d) * lanes + i));
            acc = _mm_add_ps(acc, _mm_mul_ps(diff, diff));
        }
        const int hits = _mm_movemask_ps(_mm_cmplt_ps(acc, _mm_set1_ps(result.worstDist())));
        if (hits == 0) continue;
        _mm_store_ps(d2, acc);
#else
        int hits = 0;
        for (int l = 0; l < 4; ++l) {
            float sum = 0.0f;
            for (int d = 0; d < dims; ++d) {
                const float diff =
                    query.x[d] -
                    v[static_cast<std::size_t>(d) * lanes + i + static_cast<std::size_t>(l)];
                sum += diff * diff;
            }
            d2[l] = sum;
            if (sum < result.worstDist()) hits |= 1 << l;
        }
        if (hits == 0) continue;
#endif
        for (int l = 0; l < 4; ++l) {
            if ((hits >> l & 1) && d2[l] < result.worstDist() && !result.addPoint(d2[l]))
                return false;
        }
    }
    return true;
}

// An exact k-d tree over the standardised samples: nanoflann's tree (built by nanoflann), searched
// by nanoflann's algorithm (nearer child first, the other only when its incrementally updated
// box distance is <= the result's worst distance), but with leaves that keep their points
// dimension-major (4 points per SIMD vector, padded with +inf, which is never nearer than
// anything), so one leaf's squared distances cost a few vector operations. Each distance is
// summed over the dimensions in order in float, as nanoflann's L2_Simple_Adaptor does, so the
// same leaves are scanned, the same candidates offered in the same order and the distances are
// the same floats. Why not nanoflann's own search: its leaf loop is scalar and a query cannot
// stop after a leaf budget (the probe of traversable()); together they cut the instructions of a
// 32-column scan 2.6x (docs/pixellaser.md).
class KdTree {
  public:
    KdTree(const Samples& samples, int leaf_size) : dims_(samples.dims) {
        // nanoflann builds the tree (its middle split); the search below walks a copy of it whose
        // leaves hold their points dimension-major for the SIMD scan.
        const Index index(dims_, samples,
                          nanoflann::KDTreeSingleIndexAdaptorParams(
                              static_cast<std::size_t>(std::max(1, leaf_size))));
        for (int d = 0; d < dims_; ++d) {
            low_.push_back(index.root_bbox[static_cast<std::size_t>(d)].low);
            high_.push_back(index.root_bbox[static_cast<std::size_t>(d)].high);
        }
        copy(samples, index, index.root_node);
    }

    /// nanoflann's findNeighbors with eps = 0: every point nearer than result.worstDist() at
    /// the time it is scanned is offered to result.addPoint (false stops the search). With
    /// leaf_budget > 0 the search also stops once that many leaves are scanned and the result
    /// is full (its mean is then an upper bound of the exact one).
    template <class Result>
    void search(const float* query, Result& result, int leaf_budget = 0) const {
        std::array<float, kMaxDims> dists;  // only the first dims_ are used
        std::fill(dists.begin(), dists.begin() + dims_, 0.0f);
        float mindist = 0.0f;
        for (int d = 0; d < dims_; ++d) {
            if (query[d] < low_[d]) {
                dists[d] = (query[d] - low_[d]) * (query[d] - low_[d]);
                mindist += dists[d];
            }
            if (query[d] > high_[d]) {
                dists[d] = (query[d] - high_[d]) * (query[d] - high_[d]);
                mindist += dists[d];
            }
        }
        Query q(query, dims_);
        q.leaves_left = leaf_budget > 0 ? leaf_budget : -1;
        // The paper's 6 features get a compile-time dimension (unrolled distance loops).
        if (dims_ == 6)
            level<6>(q, 0, mindist, dists.data(), result);
        else
            level<0>(q, 0, mindist, dists.data(), result);
    }

  private:
    struct Node {
        int dim = -1;             // split dimension; -1 for a leaf
        float low = 0, high = 0;  // largest value of the low child, smallest of the high one
        int child1 = -1, child2 = -1;
        std::size_t block = 0;  // leaf: first value in values_ (dims_ rows of `lanes`)
        int lanes = 0;          // leaf: points rounded up to a multiple of 4
    };

    using Index = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Samples>,
                                                      Samples, -1, std::uint32_t>;

    // Appends nanoflann's node (and its subtree) to nodes_; returns its id.
    int copy(const Samples& s, const Index& index, const Index::Node* from) {
        const int id = static_cast<int>(nodes_.size());
        nodes_.emplace_back();
        if (from->child1 == nullptr && from->child2 == nullptr) {
            const std::size_t begin = from->node_type.lr.left, end = from->node_type.lr.right;
            const auto dims = static_cast<std::size_t>(dims_);
            Node& leaf = nodes_[static_cast<std::size_t>(id)];
            leaf.lanes = static_cast<int>((end - begin + 3) / 4 * 4);
            leaf.block = values_.size();
            const auto lanes = static_cast<std::size_t>(leaf.lanes);
            values_.resize(values_.size() + lanes * dims, std::numeric_limits<float>::infinity());
            for (std::size_t i = begin; i < end; ++i) {
                for (std::size_t d = 0; d < dims; ++d) {
                    values_[leaf.block + d * lanes + (i - begin)] =
                        s.kdtree_get_pt(index.vAcc[i], d);
                }
            }
            return id;
        }
        const int child1 = copy(s, index, from->child1);
        const int child2 = copy(s, index, from->child2);
        Node& node = nodes_[static_cast<std::size_t>(id)];
        node.dim = from->node_type.sub.divfeat;
        node.low = from->node_type.sub.divlow;
        node.high = from->node_type.sub.divhigh;
        node.child1 = child1;
        node.child2 = child2;
        return id;
    }

    template <int Dim, class Result>
    bool level(const Query& query, int id, float mindist, float* dists, Result& result) const {
        const Node& node = nodes_[static_cast<std::size_t>(id)];
        if (node.dim < 0) {
            if (!scan_leaf<Dim>(node, query, result)) return false;
            if (query.leaves_left > 0) --query.leaves_left;
            return query.leaves_left != 0 || !result.full();
        }
        const float val = query.x[node.dim];
        const float diff1 = val - node.low, diff2 = val - node.high;
        int best = node.child1, other = node.child2;
        float cut = (val - node.high) * (val - node.high);
        if (!(diff1 + diff2 < 0)) {
            std::swap(best, other);
            cut = (val - node.low) * (val - node.low);
        }
        if (!level<Dim>(query, best, mindist, dists, result)) return false;
        const float dst = dists[node.dim];
        mindist = mindist + cut - dst;
        dists[node.dim] = cut;
        if (mindist <= result.worstDist()) {
            if (!level<Dim>(query, other, mindist, dists, result)) return false;
        }
        dists[node.dim] = dst;
        return true;
    }

    // Dim > 0: the dimension as a constant (== dims_), 0: dims_ at run time.
    template <int Dim, class Result>
#if defined(__GNUC__)
    __attribute__((noinline))  // inlined into the recursion, it makes the descent slower
#endif
    bool
    scan_leaf(const Node& leaf, const Query& query, Result& result) const {
        return scan_block<Dim>(values_.data() + leaf.block, static_cast<std::size_t>(leaf.lanes),
                               dims_, query, result);
    }

    int dims_;
    std::vector<float> low_, high_;  // bounding box of all points
    std::vector<Node> nodes_;        // root first
    std::vector<float> values_;      // leaves, dimension-major
};

// The N nearest squared distances, ascending, as nanoflann::KNNResultSet keeps them (equal
// distances keep the earlier one, so the multiset of the N smallest is the same); the mean
// takes the square roots when it is asked for (rarely: insertions are the hot part). Two
// optional exact shortcuts:
// - a stop rule (set_stop): once the set holds N candidates, their mean is an upper bound of
//   the final mean (each sorted candidate is >= the final distance of the same rank, and the
//   sums run over the same ascending order with monotone rounding), so the search ends as soon
//   as that upper bound already decides;
// - a radius cap (set_cap): only points with squared distance < cap are searched (the k-d tree
//   prunes everything beyond it, which is what makes a far query cheap). When fewer than N
//   points lie inside, the missing ones are all >= sqrt(cap) away, so lower_bound() (the found
//   distances followed by sqrt(cap) for each missing one, summed in the same order) is a lower
//   bound of the final mean; when N lie inside, the set is the exact answer.
class NearestSet {
  public:
    using DistanceType = float;
    explicit NearestSet(std::size_t n) : n_(n) {}

    /// Stop once upper_decides(mean of the N candidates) is true.
    template <class Decides>
    void set_stop(const Decides& upper_decides) {
        stop_ = &call<Decides>;
        stop_context_ = &upper_decides;
    }
    void set_cap(float cap_d2) { cap_ = cap_d2; }
    bool stopped() const { return stopped_; }

    std::size_t size() const { return count_; }
    bool full() const { return count_ == n_; }
    float worstDist() const { return count_ == n_ ? d2_[n_ - 1] : cap_; }
    // KdTree offers the points closer than worstDist(); returning false ends the search.
    bool addPoint(float d2) {
        if (count_ == n_ && !(d2 < d2_[n_ - 1])) return true;
        std::size_t i = count_ < n_ ? count_++ : n_ - 1;
        for (; i > 0 && d2_[i - 1] > d2; --i) d2_[i] = d2_[i - 1];
        d2_[i] = d2;
        if (stop_ && count_ == n_) stopped_ = stop_(stop_context_, mean_distance());
        return !stopped_;
    }
    // PixelLaser 2.3: mean Euclidean distance to the N nearest samples.
    double mean_distance() const {
        double sum = 0.0;
        for (std::size_t i = 0; i < count_; ++i) sum += std::sqrt(static_cast<double>(d2_[i]));
        return count_ ? sum / static_cast<double>(count_) : 0.0;
    }
    /// With a cap and fewer than N points inside it: a lower bound of the final mean (above).
    double lower_bound() const {
        double sum = 0.0;
        for (std::size_t i = 0; i < count_; ++i) sum += std::sqrt(static_cast<double>(d2_[i]));
        const double missing = std::sqrt(static_cast<double>(cap_));
        for (std::size_t i = count_; i < n_; ++i) sum += missing;
        return sum / static_cast<double>(n_);
    }

  private:
    template <class Decides>
    static bool call(const void* context, double mean) {
        return (*static_cast<const Decides*>(context))(mean);
    }
    static constexpr float kFar = std::numeric_limits<float>::max();
    std::size_t n_, count_ = 0;
    float cap_ = kFar;
    bool stopped_ = false;
    bool (*stop_)(const void*, double) = nullptr;
    const void* stop_context_ = nullptr;
    // Written before read (count_); not initialised, as a query builds one or two per patch.
    std::array<float, kMaxNeighbors> d2_;
};

// Exact N-nearest search into `result`.
void find_nearest(const KdTree& tree, const float* query, NearestSet& result, int leaf_budget = 0) {
    tree.search(query, result, leaf_budget);
}

double mean_knn_distance(const KdTree& tree, const float* query, std::size_t n) {
    NearestSet result(n);
    find_nearest(tree, query, result);
    return result.mean_distance();
}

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
