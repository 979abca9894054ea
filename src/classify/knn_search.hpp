#pragma once
// The nearest-neighbour search behind KnnRatioClassifier (PixelLaser 2.3): row-major samples, a
// k-d tree (nanoflann's build) whose leaves are scanned as dimension-major SIMD blocks, and the
// bounded nearest set. An internal header: only the classifier's source includes it, so the
// hot loops stay inlined into its queries.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <vector>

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
inline void find_nearest(const KdTree& tree, const float* query, NearestSet& result,
                         int leaf_budget = 0) {
    tree.search(query, result, leaf_budget);
}

inline double mean_knn_distance(const KdTree& tree, const float* query, std::size_t n) {
    NearestSet result(n);
    find_nearest(tree, query, result);
    return result.mean_distance();
}

}  // namespace knn_detail

}  // namespace monoscan::classify
