#include "classify/knn_classifier.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <variant>

#include <nanoflann.hpp>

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

// Row-major float samples as a nanoflann dataset.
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
        return false;
    }
};

// nanoflann allocates per query unless the dimension is a template constant, so the common
// sizes (the paper's 6, the study's 1 and 2) get their own instantiation.
template <int Dim>
using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Samples>,
                                                 Samples, Dim, std::uint32_t>;

using AnyTree = std::variant<std::unique_ptr<Tree<1>>, std::unique_ptr<Tree<2>>,
                             std::unique_ptr<Tree<6>>, std::unique_ptr<Tree<-1>>>;

AnyTree make_tree(const Samples& s) {
    // Leaf size 16: measured 10-15 % faster queries than 10 on 2 x 1280 six-dimensional
    // samples (4, 8 and 32 were no better); the results do not depend on it (exact search).
    const nanoflann::KDTreeSingleIndexAdaptorParams params(16);
    switch (s.dims) {
        case 1:
            return std::make_unique<Tree<1>>(1, s, params);
        case 2:
            return std::make_unique<Tree<2>>(2, s, params);
        case 6:
            return std::make_unique<Tree<6>>(6, s, params);
        default:
            return std::make_unique<Tree<-1>>(s.dims, s, params);
    }
}

// The N nearest squared distances, ascending, as nanoflann::KNNResultSet keeps them (equal
// distances keep the earlier one, so the multiset of the N smallest is the same), with their
// square roots cached so the mean costs N additions. Two optional exact shortcuts:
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
    // nanoflann calls this for points closer than worstDist() at the start of a leaf;
    // returning false ends the search.
    bool addPoint(float d2, std::uint32_t /*index*/) {
        if (count_ == n_ && !(d2 < d2_[n_ - 1])) return true;
        std::size_t i = count_ < n_ ? count_++ : n_ - 1;
        for (; i > 0 && d2_[i - 1] > d2; --i) {
            d2_[i] = d2_[i - 1];
            d_[i] = d_[i - 1];
        }
        d2_[i] = d2;
        d_[i] = std::sqrt(static_cast<double>(d2));
        if (stop_ && count_ == n_) stopped_ = stop_(stop_context_, mean_distance());
        return !stopped_;
    }
    // PixelLaser 2.3: mean Euclidean distance to the N nearest samples.
    double mean_distance() const {
        double sum = 0.0;
        for (std::size_t i = 0; i < count_; ++i) sum += d_[i];
        return count_ ? sum / static_cast<double>(count_) : 0.0;
    }
    /// With a cap and fewer than N points inside it: a lower bound of the final mean (above).
    double lower_bound() const {
        double sum = 0.0;
        for (std::size_t i = 0; i < count_; ++i) sum += d_[i];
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
    std::array<float, kMaxNeighbors> d2_{};
    std::array<double, kMaxNeighbors> d_{};
};

// Exact N-nearest search (eps = 0) into `result`.
void find_nearest(const AnyTree& tree, const float* query, NearestSet& result) {
    std::visit(
        [&](const auto& t) {
            t->findNeighbors(result, query, nanoflann::SearchParams(32, 0.0f, false));
        },
        tree);
}

double mean_knn_distance(const AnyTree& tree, const float* query, std::size_t n) {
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
    AnyTree trav_tree, untrav_tree;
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
    impl_->trav_tree = make_tree(impl_->trav);
    impl_->untrav_tree = make_tree(impl_->untrav);
}

KnnRatioClassifier::~KnnRatioClassifier() = default;
KnnRatioClassifier::KnnRatioClassifier(KnnRatioClassifier&&) noexcept = default;
KnnRatioClassifier& KnnRatioClassifier::operator=(KnnRatioClassifier&&) noexcept = default;

KnnScore KnnRatioClassifier::score_details(const float* features) const {
    std::array<float, kMaxDims> q{};
    impl_->standardization.apply(features, q.data());
    const double d_trav = mean_knn_distance(impl_->trav_tree, q.data(), impl_->trav_neighbors);
    const double d_untrav =
        mean_knn_distance(impl_->untrav_tree, q.data(), impl_->untrav_neighbors);
    return make_score(d_trav, d_untrav);
}

double KnnRatioClassifier::score(const float* features) const {
    return score_details(features).score;
}

bool KnnRatioClassifier::traversable(const float* features) const {
    std::array<float, kMaxDims> q{};
    impl_->standardization.apply(features, q.data());
    const double threshold = impl_->config.threshold;
    // PixelLaser 2.3: scores below the threshold are untraversable.
    const auto floor_for = [threshold](double d_trav, double d_untrav) {
        return make_score(d_trav, d_untrav).score >= threshold;
    };
    // The obstacle query in full, then the floor query only as far as the decision needs (see
    // NearestSet). The score falls as d_trav grows: an upper bound of d_trav that passes proves
    // floor (most patches of a bottom-up search), a lower bound that fails proves an obstacle.
    // Measured: cheaper than the other order on simulated lab frames and on the benchmark's.
    const double d_untrav =
        mean_knn_distance(impl_->untrav_tree, q.data(), impl_->untrav_neighbors);
    const auto upper_decides = [&](double upper) { return floor_for(upper, d_untrav); };
    NearestSet trav(impl_->trav_neighbors);
    trav.set_stop(upper_decides);
    // Search only within kCapFactor times the d_trav at which the decision flips.
    const double cap = kCapFactor * d_untrav / threshold;
    trav.set_cap(
        static_cast<float>(std::min(cap * cap, double{std::numeric_limits<float>::max()})));
    find_nearest(impl_->trav_tree, q.data(), trav);
    if (trav.stopped()) return true;
    if (trav.full()) return floor_for(trav.mean_distance(), d_untrav);  // exact
    if (!floor_for(trav.lower_bound(), d_untrav)) return false;
    return floor_for(mean_knn_distance(impl_->trav_tree, q.data(), impl_->trav_neighbors),
                     d_untrav);
}

int KnnRatioClassifier::dims() const { return impl_->dims; }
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
