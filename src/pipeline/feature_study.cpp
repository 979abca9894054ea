// PixelLaser 2.2's feature study, and beyond the paper the search settings chosen per
// environment (search_setting_study) and the brightness augmentation.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <tbb/parallel_for.h>

#include "classify/knn_classifier.hpp"
#include "classify/roc_auc.hpp"
#include "features/patch_features.hpp"
#include "pipeline/illumination.hpp"
#include "pipeline/pixellaser.hpp"
#include "pipeline/pixellaser_steps.hpp"
#include "segment/column_search.hpp"

namespace monoscan::pipeline {

namespace {

// The two-fold error of a search study's best setting (its first; HUGE_VAL when it has none):
// what the study's choices of feature set and augmentation compare.
double best_error(const std::vector<SearchSettingScore>& search) {
    return search.empty() ? HUGE_VAL : search.front().mean_error_px;
}

// Keeps the listed columns of row-major samples.
std::vector<float> select_dims(const std::vector<float>& m, int dims,
                               const std::vector<int>& keep) {
    const std::size_t rows = m.size() / static_cast<std::size_t>(dims);
    std::vector<float> out;
    out.reserve(rows * keep.size());
    for (std::size_t r = 0; r < rows; ++r) {
        for (const int k : keep) out.push_back(m[r * dims + k]);
    }
    return out;
}

std::vector<SearchSettingScore> search_setting_study_lit(const std::vector<LabelledFrame>& train,
                                                         const std::vector<LabelledFrame>& test,
                                                         const PixelLaserConfig& config,
                                                         std::uint64_t seed);

}  // namespace

FeatureStudy feature_study(const std::vector<LabelledFrame>& train_in,
                           const std::vector<LabelledFrame>& test_in,
                           const PixelLaserConfig& config, std::uint64_t seed,
                           const std::vector<features::Feature>& search_set,
                           const StudyProgress& progress, const StudyPool& pool) {
    config.validate();
    // The frames once normalised (lightmap_strength), then every step of the study uses them.
    const std::vector<LabelledFrame> train = with_illumination(train_in, config.lightmap_strength);
    const std::vector<LabelledFrame> test = with_illumination(test_in, config.lightmap_strength);
    features::FeatureSet all = features::FeatureSet::all();
    all.hsv_smoothing = config.features.hsv_smoothing;
    const auto has = [](const std::vector<features::Feature>& set, features::Feature f) {
        return std::find(set.begin(), set.end(), f) != set.end();
    };
    for (const features::Feature f : pool.extra)
        if (!pool.always && !has(all.features, f)) all.features.push_back(f);
    const int s = config.search.patch_size;
    // The test patches are the frames as they are: augmentation is part of the training.
    const detail::Samples tr =
        detail::sample_features(train, all, s, config.patches_per_group, config.augment_gain,
                                config.augment_keep_noise, seed);
    const detail::Samples te =
        detail::sample_features(test, all, s, config.patches_per_group, 1.0, false, seed + 1);
    detail::check_classes(tr);
    if (te.trav.empty() || te.untrav.empty()) {
        throw std::invalid_argument(std::string("the test frames give no ") +
                                    (te.trav.empty() ? "floor" : "obstacle") + " patches");
    }
    const int d = all.dims();
    FeatureStudy study;
    study.hsv_smoothing = all.hsv_smoothing;
    study.augment_gain = config.augment_gain;
    study.lightmap_strength = config.lightmap_strength;
    study.given = search_set;
    study.train_patches = (tr.trav.size() + tr.untrav.size()) / d;
    study.test_patches = (te.trav.size() + te.untrav.size()) / d;
    // A set's scores on the test patches: the paper's accuracy at the configured threshold, and
    // the ROC AUC of the traversability score, which ranks the sets (see FeatureScore).
    const auto score_set = [&](const std::vector<int>& keep) {
        const int k = static_cast<int>(keep.size());
        const classify::KnnRatioClassifier clf(select_dims(tr.trav, d, keep),
                                               select_dims(tr.untrav, d, keep), k, config.knn);
        std::vector<double> trav_scores, untrav_scores;
        for (const auto* m : {&te.trav, &te.untrav}) {
            auto& scores = m == &te.trav ? trav_scores : untrav_scores;
            const std::vector<float> x = select_dims(*m, d, keep);
            for (std::size_t i = 0; i < x.size(); i += keep.size())
                scores.push_back(clf.score(x.data() + i));
        }
        const double t = config.knn.threshold;
        const auto right = std::count_if(trav_scores.begin(), trav_scores.end(),
                                         [t](double v) { return v >= t; }) +
                           std::count_if(untrav_scores.begin(), untrav_scores.end(),
                                         [t](double v) { return v < t; });
        FeatureScore score;
        for (const int i : keep) score.features.push_back(all.features[i]);
        score.accuracy = static_cast<double>(right) / static_cast<double>(study.test_patches);
        score.auc = classify::roc_auc(trav_scores, std::move(untrav_scores));
        return score;
    };
    for (int i = 0; i < d; ++i) {
        study.singles.push_back(score_set({i}));
        for (int j = i + 1; j < d; ++j) study.pairs.push_back(score_set({i, j}));
    }
    const auto best_first = [](const FeatureScore& a, const FeatureScore& b) {
        return a.auc != b.auc ? a.auc > b.auc : a.accuracy > b.accuracy;
    };
    std::stable_sort(study.singles.begin(), study.singles.end(), best_first);
    std::stable_sort(study.pairs.begin(), study.pairs.end(), best_first);
    // Forward selection from a pair while the AUC rises (ties keep the lower feature index:
    // deterministic). The path from the best pair is FeatureStudy::forward.
    const auto index_of = [&](features::Feature f) {
        return static_cast<int>(std::find(all.features.begin(), all.features.end(), f) -
                                all.features.begin());
    };
    const auto grow = [&](const FeatureScore& pair) {
        std::vector<int> chosen = {index_of(pair.features[0]), index_of(pair.features[1])};
        FeatureScore best = pair;
        std::vector<FeatureScore> path;
        while (static_cast<int>(chosen.size()) < std::min(d, FeatureStudy::kMaxForwardFeatures)) {
            int add = -1;
            for (int i = 0; i < d; ++i) {
                if (std::find(chosen.begin(), chosen.end(), i) != chosen.end()) continue;
                std::vector<int> trial = chosen;
                trial.push_back(i);
                FeatureScore score = score_set(trial);
                if (score.auc > best.auc) best = std::move(score), add = i;
            }
            if (add < 0) break;
            chosen.push_back(add);
            path.push_back(best);
        }
        return path;
    };
    study.forward = grow(study.pairs.front());
    // The candidates: where the forward selection from each of the best pairs ends, each set
    // once. Near the top the patch AUCs differ by less than their noise (the study's test
    // patches are mostly easy), so the AUC alone picks among near-tied paths; the whole search
    // on the frames both ways round decides between them (FeatureStudy::candidates).
    std::vector<std::vector<features::Feature>> candidates;
    if (search_set.empty()) {
        const std::size_t starts = std::min(study.pairs.size(), FeatureStudy::kForwardStarts);
        for (std::size_t p = 0; p < starts; ++p) {
            const std::vector<FeatureScore> path = p == 0 ? study.forward : grow(study.pairs[p]);
            std::vector<features::Feature> set =
                path.empty() ? study.pairs[p].features : path.back().features;
            const auto same_set = [&](const std::vector<features::Feature>& other) {
                return std::is_permutation(set.begin(), set.end(), other.begin(), other.end());
            };
            if (std::none_of(candidates.begin(), candidates.end(), same_set))
                candidates.push_back(std::move(set));
        }
        if (pool.always)  // each candidate with the extras appended
            for (auto& set : candidates)
                for (const features::Feature f : pool.extra)
                    if (!has(set, f)) set.push_back(f);
    } else {
        candidates.push_back(search_set);
    }
    // Each candidate's search study, best first within it; the lowest best error wins, the
    // earlier candidate (from the better pair) on ties. Independent of each other, so run in
    // parallel.
    std::mutex progress_mutex;
    const auto report = [&](std::size_t slots) {
        if (!progress) return;
        const std::lock_guard<std::mutex> lock(progress_mutex);
        for (std::size_t k = 0; k < slots; ++k) progress();
    };
    report(FeatureStudy::kForwardStarts -
           std::min(FeatureStudy::kForwardStarts, candidates.size()));
    std::vector<std::vector<SearchSettingScore>> searches(candidates.size());
    tbb::parallel_for(std::size_t{0}, candidates.size(), [&](std::size_t c) {
        PixelLaserConfig with_set = config;
        with_set.features.features = candidates[c];
        searches[c] = search_setting_study_lit(train, test, with_set, seed);
        report(1);
    });
    std::size_t winner = 0;
    for (std::size_t c = 0; c < candidates.size(); ++c) {
        if (best_error(searches[c]) < best_error(searches[winner])) winner = c;
        if (search_set.empty())
            study.candidates.push_back({candidates[c], best_error(searches[c])});
    }
    study.chosen_candidate = winner;
    study.search = std::move(searches[winner]);
    return study;
}

FeatureStudy feature_study_choosing_augmentation(const std::vector<LabelledFrame>& train,
                                                 const std::vector<LabelledFrame>& test,
                                                 const PixelLaserConfig& config, double gain,
                                                 std::uint64_t seed,
                                                 const std::vector<features::Feature>& search_set,
                                                 const StudyProgress& progress,
                                                 const StudyPool& pool) {
    PixelLaserConfig off = config;
    off.augment_gain = 1.0;
    FeatureStudy best = feature_study(train, test, off, seed, search_set, progress, pool);
    if (gain == 1.0) return best;
    PixelLaserConfig on = config;
    on.augment_gain = gain;
    FeatureStudy augmented = feature_study(train, test, on, seed, search_set, progress, pool);
    const auto error = [](const FeatureStudy& s) { return best_error(s.search); };
    std::vector<FeatureStudy::AugmentScore> scores = {{1.0, error(best)}, {gain, error(augmented)}};
    if (error(augmented) < error(best)) best = std::move(augmented);
    best.augment_scores = std::move(scores);
    return best;
}

std::vector<features::Feature> FeatureStudy::suggested_features() const {
    if (!given.empty()) return given;
    if (chosen_candidate < candidates.size()) return candidates[chosen_candidate].features;
    if (!forward.empty()) return forward.back().features;
    if (!pairs.empty()) return pairs.front().features;
    return {};
}

namespace {

// One direction of search_setting_study: trains on `train`, searches `test`, and adds each
// setting's counts and error sum (not yet divided) to `scores`, which hold the grid's settings
// in its order (confirm, then threshold, then thin-bar contrast, then side-edge contrast, then
// snap radius).
void add_search_scores(const std::vector<LabelledFrame>& train,
                       const std::vector<LabelledFrame>& test, const PixelLaserConfig& config,
                       std::uint64_t seed, std::vector<SearchSettingScore>& scores) {
    if (scores.size() != FeatureStudy::kSearchSettings)
        throw std::logic_error("add_search_scores: one score per setting of the grid");
    const PixelLaserModel base = detail::train_lit(train, config, seed);
    // One classifier per threshold (the k-d trees are the same; the threshold is a member).
    std::vector<classify::KnnRatioClassifier> classifiers;
    for (const double t : FeatureStudy::kThresholdGrid) {
        PixelLaserModel m = base;
        m.config.knn.threshold = t;
        classifiers.push_back(detail::make_classifier(m));
    }
    // The stopping rules, one per run of kRadii scores (the radius varies fastest), each with
    // its own raw offset. They search without snapping; the raw rows are snapped below with
    // each radius of the grid.
    constexpr std::size_t kRadii = FeatureStudy::kSnapRadiusGrid.size();
    std::vector<detail::OffsetSetting> settings;
    for (std::size_t k = 0; k < scores.size(); k += kRadii) {
        const SearchSettingScore& rule = scores[k];
        const auto t = std::find(FeatureStudy::kThresholdGrid.begin(),
                                 FeatureStudy::kThresholdGrid.end(), rule.threshold) -
                       FeatureStudy::kThresholdGrid.begin();
        detail::OffsetSetting s{&classifiers.at(static_cast<std::size_t>(t)), base.config.search};
        s.search.confirm_patches = rule.confirm_patches;
        s.search.thin_min_contrast = rule.thin_min_contrast;
        s.search.side_min_contrast = rule.side_min_contrast;
        s.search.snap_to_edge = false;
        settings.push_back(s);
    }
    const segment::ColumnSearchConfig& snap = base.config.search;
    // The study's searches keep to the whole frame, offsets and scores alike (moving them below
    // the horizon, a miss scored at the horizon or at row 0, changed its choices for the worse:
    // docs/results.md, "Raw offset below the horizon").
    const std::vector<double> offsets =
        detail::measure_raw_offsets(config.features, train, settings);
    std::vector<segment::ColumnSearcher> searchers;
    for (std::size_t k = 0; k < settings.size(); ++k) {
        settings[k].search.raw_offset_px = offsets[k];
        searchers.emplace_back(settings[k].search);
    }
    features::PatchFeatureExtractor extractor(config.features);
    // Then each setting searches the test frames, each ray scored against the truth.
    segment::Boundary found;
    for (const LabelledFrame& f : test) {
        extractor.prepare(f.bgr);
        const std::vector<int> columns =
            segment::evenly_spaced_columns(f.bgr.cols, FeatureStudy::kSearchColumns);
        const float top = static_cast<float>(
            std::min(config.search.top_row, f.bgr.rows - config.search.patch_size));
        for (std::size_t k = 0; k < settings.size(); ++k) {
            searchers[k].search(f.bgr, extractor, *settings[k].classifier, columns, found);
            for (std::size_t j = 0; j < kRadii; ++j) {
                // found.rows: the raw rows (the searchers do not snap), else snapped with radius j.
                if (snap.snap_to_edge)
                    segment::snap_boundary(f.bgr, FeatureStudy::kSnapRadiusGrid[j],
                                           snap.snap_min_gradient, snap.snap_edge, found);
                SearchSettingScore& r = scores[k * kRadii + j];
                for (std::size_t i = 0; i < found.size(); ++i) {
                    const float truth = f.boundary_row[static_cast<std::size_t>(found.columns[i])];
                    const float row = found.rows[i];
                    if (!std::isfinite(truth)) {
                        // Not scored, as eval leaves out beams without a true range (the truth
                        // may also just not know: unlabelled pixels of real frames).
                        if (std::isfinite(row)) ++r.spurious;
                        continue;
                    }
                    ++r.rays;
                    if (!std::isfinite(row)) ++r.missed;
                    // A missing boundary claims "floor up to the top of the search region".
                    const float b = std::isfinite(row) ? row : top;
                    r.mean_error_px += std::abs(static_cast<double>(b) - truth);  // sum for now
                }
            }
        }
    }
}

}  // namespace

std::vector<SearchSettingScore> search_setting_study(const std::vector<LabelledFrame>& train,
                                                     const std::vector<LabelledFrame>& test,
                                                     const PixelLaserConfig& config,
                                                     std::uint64_t seed) {
    config.validate();
    return search_setting_study_lit(with_illumination(train, config.lightmap_strength),
                                    with_illumination(test, config.lightmap_strength), config,
                                    seed);
}

namespace {
std::vector<SearchSettingScore> search_setting_study_lit(const std::vector<LabelledFrame>& train,
                                                         const std::vector<LabelledFrame>& test,
                                                         const PixelLaserConfig& config,
                                                         std::uint64_t seed) {
    if (test.empty()) throw std::invalid_argument("search study: no test frames");
    for (std::size_t i = 0; i < test.size(); ++i) detail::check_frame(test[i], i);
    std::vector<SearchSettingScore> out;
    for (const int confirm : FeatureStudy::kConfirmGrid) {
        for (const double t : FeatureStudy::kThresholdGrid) {
            for (const double thin : FeatureStudy::kThinContrastGrid) {
                for (const double side : FeatureStudy::kSideContrastGrid) {
                    for (const int radius : FeatureStudy::kSnapRadiusGrid) {
                        SearchSettingScore r;
                        r.confirm_patches = confirm;
                        r.threshold = t;
                        r.thin_min_contrast = thin;
                        r.side_min_contrast = side;
                        r.snap_radius_px = radius;
                        out.push_back(r);
                    }
                }
            }
        }
    }
    // Both ways round (two-fold cross-validation): twice the rays for the same frames, and a
    // setting must work on both halves.
    add_search_scores(train, test, config, seed, out);
    std::vector<SearchSettingScore> back = out;
    try {
        add_search_scores(test, train, config, seed, back);
        out = std::move(back);
    } catch (const std::invalid_argument&) {
        // The test frames cannot train a model (e.g. no boundary in them): one way only.
    }
    for (SearchSettingScore& r : out)
        r.mean_error_px /= static_cast<double>(std::max<std::size_t>(r.rays, 1));
    // The grid starts with the defaults, so a stable sort lets them win ties.
    std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
        return a.mean_error_px < b.mean_error_px;
    });
    return out;
}
}  // namespace

}  // namespace monoscan::pipeline
