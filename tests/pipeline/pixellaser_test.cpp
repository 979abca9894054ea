#include "pipeline/pixellaser.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <stdexcept>
#include <tuple>

#include "../segment/synthetic_scene.hpp"

namespace monoscan::pipeline {
namespace {

std::vector<LabelledFrame> frames(unsigned first_seed, int count) {
    std::vector<LabelledFrame> out;
    for (int i = 0; i < count; ++i) {
        const auto s = testing::make_scene(160, 120, 45.0 + 4 * i, 8.0 + i, first_seed + i);
        out.push_back({s.bgr, s.boundary});
    }
    return out;
}

TEST(PixelLaser, TrainingSamplesFollowSection21) {
    const auto f = frames(1, 2);
    const auto patches = sample_training_patches(160, 120, f[0].boundary_row, 20, 32, 9);
    int trav = 0, untrav = 0;
    for (const PatchSample& p : patches) {
        EXPECT_GE(p.x, 0);
        EXPECT_LE(p.x + 20, 160);
        EXPECT_GE(p.y, 0);
        EXPECT_LE(p.y + 20, 120);
        ++(p.traversable ? trav : untrav);
        if (p.x == 0 || p.x == 140) continue;  // clamped at the image border: column unknown
        const float b = f[0].boundary_row[p.x + 10];
        // Untraversable patches lie entirely above the boundary, traversable ones below it.
        if (p.traversable) {
            EXPECT_GT(p.y, b);
        } else {
            EXPECT_LE(p.y + 19, b);
        }
    }
    EXPECT_EQ(trav, 64);  // 32 immediately below + 32 further below
    EXPECT_EQ(untrav, 64);
    // Deterministic for a seed.
    const auto again = sample_training_patches(160, 120, f[0].boundary_row, 20, 32, 9);
    ASSERT_EQ(again.size(), patches.size());
    EXPECT_EQ(again[5].y, patches[5].y);

    const PixelLaserModel model = train_pixellaser(f, PixelLaserConfig{}, 3);
    EXPECT_EQ(model.dims, 6);
    EXPECT_EQ(model.traversable.size(), 2u * 64u * 6u);
    EXPECT_EQ(model.untraversable.size(), 2u * 64u * 6u);
    EXPECT_TRUE(model.standardization.has_value());
}

TEST(PixelLaser, AugmentGainTrainsOnBrightnessScaledCopiesOfTheFrames) {
    const auto f = frames(1, 2);
    PixelLaserConfig config;
    config.features = features::FeatureSet::parse("red_mean,green_var");
    const PixelLaserModel plain = train_pixellaser(f, config, 3);
    config.augment_gain = 1.5;
    config.augment_keep_noise = false;  // the copies' values scaled, nothing added
    const PixelLaserModel augmented = train_pixellaser(f, config, 3);
    // Reference: a plain model of the frames followed by their copies scaled by hand by 1.5^-1,
    // 1.5^-1/2, 1.5^1/2 and 1.5, each copy sampled as the frame at its place in that list.
    std::vector<LabelledFrame> list = f;
    for (const double gain : {1 / 1.5, 1 / std::sqrt(1.5), std::sqrt(1.5), 1.5}) {
        for (const LabelledFrame& frame : f) {
            cv::Mat scaled;
            frame.bgr.convertTo(scaled, -1, gain);
            list.push_back({scaled, frame.boundary_row});
        }
    }
    PixelLaserConfig one_gain = config;
    one_gain.augment_gain = 1.0;
    const PixelLaserModel by_hand = train_pixellaser(list, one_gain, 3);
    ASSERT_EQ(augmented.traversable.size(), 5 * plain.traversable.size());
    EXPECT_EQ(augmented.traversable, by_hand.traversable);
    EXPECT_EQ(augmented.untraversable, by_hand.untraversable);
    // The unscaled frames come first and sample as without augmentation.
    EXPECT_TRUE(std::equal(plain.traversable.begin(), plain.traversable.end(),
                           augmented.traversable.begin()));
    // Darker copies have darker patches: the mean red of the first copy's floor patches.
    const auto mean_red = [](const std::vector<float>& s, std::size_t from, std::size_t to) {
        double sum = 0;
        for (std::size_t i = from; i < to; i += 2) sum += s[i];
        return sum / static_cast<double>((to - from) / 2);
    };
    const std::size_t n = plain.traversable.size();
    EXPECT_NEAR(mean_red(augmented.traversable, n, 2 * n), mean_red(plain.traversable, 0, n) / 1.5,
                5.0);
    config.augment_gain = 0.5;
    EXPECT_THROW(config.validate(), std::invalid_argument);
    config.augment_gain = 4.5;
    EXPECT_THROW(config.validate(), std::invalid_argument);
}

TEST(PixelLaser, DarkerCopiesKeepTheFramesNoise) {
    // Frames of flat floor and flat wall with white noise of 6 levels: a patch's green variance
    // is then about 36 at any brightness, as in a frame taken darker.
    std::vector<LabelledFrame> f;
    for (unsigned seed = 1; seed <= 2; ++seed) {
        cv::Mat values(120, 160, CV_32FC3);
        values.rowRange(0, 50).setTo(cv::Scalar(150, 170, 190));
        values.rowRange(50, 120).setTo(cv::Scalar(90, 100, 110));
        cv::Mat noise(values.size(), values.type());
        cv::RNG rng(seed);
        rng.fill(noise, cv::RNG::NORMAL, cv::Scalar::all(0.0), cv::Scalar::all(6.0));
        cv::Mat bgr;
        cv::Mat(values + noise).convertTo(bgr, CV_8UC3);
        f.push_back({bgr, std::vector<float>(160, 49.0f)});
    }
    PixelLaserConfig config;
    config.features = features::FeatureSet::parse("green_mean,green_var");
    config.augment_gain = 2.0;
    const PixelLaserModel kept = train_pixellaser(f, config, 3);
    config.augment_keep_noise = false;
    const PixelLaserModel scaled = train_pixellaser(f, config, 3);
    // Copies in order: the frames, then gains 1/2, 1/sqrt(2), sqrt(2), 2 (kAugmentSteps).
    const std::size_t n = kept.traversable.size() / 5;  // floats per copy
    ASSERT_EQ(kept.traversable.size(), scaled.traversable.size());
    const auto mean_var = [&](const std::vector<float>& s, std::size_t copy) {
        double sum = 0;
        for (std::size_t i = copy * n + 1; i < (copy + 1) * n; i += 2) sum += s[i];
        return sum / static_cast<double>(n / 2);
    };
    EXPECT_NEAR(mean_var(kept.traversable, 0), 36.0, 4.0);
    EXPECT_NEAR(mean_var(kept.traversable, 1), 36.0, 4.0);        // gain 1/2, noise kept
    EXPECT_NEAR(mean_var(scaled.traversable, 1), 36.0 / 4, 1.5);  // scaled down with the values
    EXPECT_NEAR(mean_var(kept.untraversable, 2), 36.0, 4.0);      // the obstacle too
    // The darker copies are as dark either way, and the frames and the brighter copies equal.
    EXPECT_NEAR(kept.traversable[n], scaled.traversable[n], 1.0);
    EXPECT_TRUE(std::equal(kept.traversable.begin(), kept.traversable.begin() + n,
                           scaled.traversable.begin()));
    EXPECT_TRUE(std::equal(kept.traversable.begin() + 3 * n, kept.traversable.end(),
                           scaled.traversable.begin() + 3 * n));
}

TEST(PixelLaser, EndToEndOnSyntheticFrames) {
    const CameraModel cam = testing::scene_camera();
    PixelLaserConfig config;
    config.search.columns = 0;  // every column
    config.scan.range_max_m = 10.0;
    const PixelLaserModel model = train_pixellaser(frames(10, 3), config, 1);
    PixelLaserScanner scanner(model, cam);
    const auto test = testing::make_scene(160, 120, 52.0, 12.0, 99);
    const auto& result = scanner.scan(test.bgr, 4.0);
    ASSERT_EQ(result.scan.size(), 160u);
    ASSERT_EQ(result.boundary.size(), 160u);
    double err = 0.0;
    for (std::size_t i = 0; i < result.boundary.size(); ++i) {
        const int c = result.boundary.columns[i];
        err += std::abs(result.boundary.rows[i] - test.boundary[c]);
        const double expected = scan::boundary_range(cam, c, test.boundary[c]);
        EXPECT_NEAR(result.scan.ranges[i], expected, 0.05 * expected) << "beam " << i;
    }
    EXPECT_LT(err / 160.0, 1.0);
    EXPECT_DOUBLE_EQ(result.scan.stamp, 4.0);
    // Patch scores of the current frame: floor at the bottom, wall at the top.
    EXPECT_TRUE(scanner.patch_traversable(70, 100));
    EXPECT_FALSE(scanner.patch_traversable(70, 0));
    EXPECT_THROW(scanner.patch_score(150, 0), std::invalid_argument);

    // Second frame reuses the scanner; 32 columns by default.
    PixelLaserScanner coarse(train_pixellaser(frames(10, 3), PixelLaserConfig{}, 1), cam);
    const auto& r32 = coarse.scan(test.bgr, 5.0);
    EXPECT_EQ(r32.scan.size(), 32u);
    const std::vector<float> rows32 = r32.boundary.rows;
    // The scan prepares features on its columns' strips only; a patch elsewhere (left edge 3)
    // falls back to the whole frame and scores as a freshly prepared extractor does.
    const PixelLaserModel m32 = train_pixellaser(frames(10, 3), PixelLaserConfig{}, 1);
    features::PatchFeatureExtractor ex(m32.config.features);
    ex.prepare(test.bgr);
    std::vector<float> f(static_cast<std::size_t>(m32.dims));
    ex.compute(3, 50, 20, f.data());
    const classify::KnnRatioClassifier clf(m32.traversable, m32.untraversable, m32.dims,
                                           m32.config.knn, *m32.standardization);
    EXPECT_DOUBLE_EQ(coarse.patch_score(3, 50), clf.score(f.data()));
    // ... and the next scan is unchanged by that.
    const auto& again = coarse.scan(test.bgr, 6.0);
    for (std::size_t i = 0; i < rows32.size(); ++i) {
        if (!std::isnan(rows32[i])) {
            EXPECT_EQ(again.boundary.rows[i], rows32[i]);
        }
    }
}

// The slow obvious reference of the raw row calibration: 64 columns a frame, searched up to
// top_row without snapping, the median of true - raw.
double reference_raw_offset(const PixelLaserModel& m, const std::vector<LabelledFrame>& fs,
                            int top_row, std::size_t& rays) {
    const classify::KnnRatioClassifier clf(m.traversable, m.untraversable, m.dims, m.config.knn,
                                           *m.standardization);
    segment::ColumnSearchConfig search = m.config.search;
    search.top_row = top_row;
    search.snap_to_edge = false;
    search.raw_offset_px = 0.0;
    segment::ColumnSearcher searcher(search);
    features::PatchFeatureExtractor ex(m.config.features);
    std::vector<double> offsets;
    for (const LabelledFrame& f : fs) {
        ex.prepare(f.bgr);
        segment::Boundary b;
        searcher.search(f.bgr, ex, clf, segment::evenly_spaced_columns(f.bgr.cols, 64), b);
        for (std::size_t i = 0; i < b.size(); ++i) {
            const float t = f.boundary_row[static_cast<std::size_t>(b.columns[i])];
            if (std::isfinite(t) && std::isfinite(b.raw_rows[i]))
                offsets.push_back(t - b.raw_rows[i]);
        }
    }
    rays = offsets.size();
    std::sort(offsets.begin(), offsets.end());
    return offsets.empty() ? 0.0 : offsets[offsets.size() / 2];
}

TEST(PixelLaser, TrainingCalibratesTheRawOffsetBelowTheFramesSearchTop) {
    std::vector<LabelledFrame> below = frames(10, 3);
    for (LabelledFrame& f : below) f.search_top_row = 40;  // true boundaries lie at rows 35-63
    const PixelLaserModel all_rows = train_pixellaser(frames(10, 3), PixelLaserConfig{}, 1);
    const PixelLaserModel horizon = train_pixellaser(below, PixelLaserConfig{}, 1);
    std::size_t rays_all = 0, rays_below = 0;
    EXPECT_EQ(all_rows.config.search.raw_offset_px,
              reference_raw_offset(all_rows, frames(10, 3), 0, rays_all));
    EXPECT_EQ(horizon.config.search.raw_offset_px,
              reference_raw_offset(horizon, below, 40, rays_below));
    // Columns whose boundary the patches from row 40 down do not reach find none; left out.
    EXPECT_GT(rays_below, 0u);
    EXPECT_LT(rays_below, rays_all);
    // Only the offset differs: the same samples.
    EXPECT_EQ(horizon.traversable, all_rows.traversable);
    EXPECT_EQ(horizon.config.search.top_row, 0);  // the model keeps no camera's horizon
}

// Frames whose floor has a bright stripe from 6 to 9 rows below the boundary: its edges are
// stronger than the boundary's, so a snap that reaches them lands there.
std::vector<LabelledFrame> striped(std::vector<LabelledFrame> fs, std::size_t count) {
    for (std::size_t i = 0; i < count && i < fs.size(); ++i) {
        LabelledFrame& f = fs[i];
        f.bgr = f.bgr.clone();
        for (int c = 0; c < f.bgr.cols; ++c) {
            const int b = static_cast<int>(f.boundary_row[static_cast<std::size_t>(c)]);
            for (int r = b + 6; r <= b + 9 && r < f.bgr.rows; ++r)
                f.bgr.at<cv::Vec3b>(r, c) = cv::Vec3b(250, 250, 250);
        }
    }
    return fs;
}

// The slow obvious reference of the fitted offset: the median as above; the offsets within
// +-8 px of it every 0.5 px, each ray's raw row moved by one and snapped as a scan snaps; the one
// with the least error over all rays (the nearest the median on a tie); kept when the frames
// it fits better outnumber those it fits worse by a one-sided sign test at 5 %, from 5 frames.
double reference_fitted_offset(const PixelLaserModel& m, const std::vector<LabelledFrame>& fs,
                               double& median, double& best_fit) {
    const classify::KnnRatioClassifier clf(m.traversable, m.untraversable, m.dims, m.config.knn,
                                           *m.standardization);
    segment::ColumnSearchConfig search = m.config.search;
    search.snap_to_edge = false;
    search.raw_offset_px = 0.0;
    segment::ColumnSearcher searcher(search);
    features::PatchFeatureExtractor ex(m.config.features);
    struct Ray {
        std::size_t frame;
        int column;
        float raw, truth;
    };
    std::vector<Ray> rays;
    std::vector<double> offsets;
    for (std::size_t k = 0; k < fs.size(); ++k) {
        ex.prepare(fs[k].bgr);
        segment::Boundary b;
        searcher.search(fs[k].bgr, ex, clf, segment::evenly_spaced_columns(fs[k].bgr.cols, 64), b);
        for (std::size_t i = 0; i < b.size(); ++i) {
            const float t = fs[k].boundary_row[static_cast<std::size_t>(b.columns[i])];
            if (!std::isfinite(t) || !std::isfinite(b.raw_rows[i])) continue;
            rays.push_back({k, b.columns[i], b.raw_rows[i], t});
            offsets.push_back(t - b.raw_rows[i]);
        }
    }
    std::sort(offsets.begin(), offsets.end());
    median = offsets[offsets.size() / 2];
    const segment::ColumnSearchConfig& snap = m.config.search;
    // A ray's error with its raw row moved by `offset` (kept inside the 120-row image, as a scan
    // keeps it) and snapped as a scan snaps it.
    const auto error_of = [&](const Ray& r, double offset) {
        const auto moved = static_cast<float>(std::clamp(r.raw + offset, 0.0, 119.0));
        return std::abs(static_cast<double>(segment::snap_to_edge(
                            fs[r.frame].bgr, r.column, moved, snap.snap_radius_px,
                            snap.snap_min_gradient, snap.snap_edge)) -
                        r.truth);
    };
    // Per frame: the sum of the rays' errors, -1 for a frame without rays.
    const auto frame_errors = [&](double offset) {
        std::vector<double> sum(fs.size(), 0.0);
        std::vector<int> n(fs.size(), 0);
        for (const Ray& r : rays) {
            sum[r.frame] += error_of(r, offset);
            ++n[r.frame];
        }
        for (std::size_t k = 0; k < fs.size(); ++k)
            if (n[k] == 0) sum[k] = -1.0;
        return sum;
    };
    double best = median, best_error = std::numeric_limits<double>::infinity();
    for (const int k : {0,  -1, 1,   -2, 2,   -3, 3,   -4, 4,   -5, 5,   -6, 6,   -7, 7,   -8, 8,
                        -9, 9,  -10, 10, -11, 11, -12, 12, -13, 13, -14, 14, -15, 15, -16, 16}) {
        double error = 0.0;
        for (const Ray& r : rays) error += error_of(r, median + 0.5 * k);
        if (error < best_error) {
            best_error = error;
            best = median + 0.5 * k;
        }
    }
    best_fit = best;
    const std::vector<double> with_best = frame_errors(best), with_median = frame_errors(median);
    int better = 0, worse = 0, frames_with_rays = 0;
    for (std::size_t k = 0; k < fs.size(); ++k) {
        if (with_best[k] < 0) continue;
        ++frames_with_rays;
        better += with_best[k] < with_median[k];
        worse += with_best[k] > with_median[k];
    }
    if (frames_with_rays < 5) return median;
    double p = 0.0, choose = 1.0;  // P(X >= better), X ~ Binomial(better + worse, 1/2)
    const int n = better + worse;
    for (int k = 0; k <= n; ++k) {
        if (k >= better) p += choose / std::pow(2.0, n);
        choose = choose * (n - k) / (k + 1);
    }
    return p <= 0.05 ? best : median;
}

TEST(PixelLaser, TrainingFitsTheRawOffsetToTheSnappedRowsWhenTheFramesAgree) {
    double median = 0.0, best = 0.0;
    // On six striped frames an offset that keeps the stripe out of the snap's reach fits every
    // frame better than the median: the fit replaces it.
    const auto six = striped(frames(80, 6), 6);
    const PixelLaserModel fitted = train_pixellaser(six, PixelLaserConfig{}, 1);
    EXPECT_EQ(fitted.config.search.raw_offset_px,
              reference_fitted_offset(fitted, six, median, best));
    EXPECT_NE(fitted.config.search.raw_offset_px, median);
    // Four frames are too few to trust a fit: the median.
    const auto four = striped(frames(80, 4), 4);
    const PixelLaserModel few = train_pixellaser(four, PixelLaserConfig{}, 1);
    EXPECT_EQ(few.config.search.raw_offset_px, reference_fitted_offset(few, four, median, best));
    EXPECT_EQ(few.config.search.raw_offset_px, median);
    EXPECT_NE(best, median);  // though the fit alone would move it
    // Stripes on three of six frames: the fit is better on the striped frames, too few of six
    // for the sign test (three of three better would give p = 1/8): the median.
    const auto half = striped(frames(80, 6), 3);
    const PixelLaserModel mixed = train_pixellaser(half, PixelLaserConfig{}, 1);
    EXPECT_EQ(mixed.config.search.raw_offset_px,
              reference_fitted_offset(mixed, half, median, best));
    EXPECT_EQ(mixed.config.search.raw_offset_px, median);
    EXPECT_NE(best, median);
}

TEST(PixelLaser, FeatureStudyRanksSinglesAndPairs) {
    const FeatureStudy study = feature_study(frames(20, 1), frames(30, 1), PixelLaserConfig{}, 1);
    EXPECT_EQ(study.singles.size(), 30u);
    EXPECT_EQ(study.pairs.size(), 435u);
    EXPECT_EQ(study.test_patches, 128u);
    EXPECT_GT(study.singles.front().accuracy, 0.9);  // the two textures differ in colour
    EXPECT_GT(study.singles.front().auc, 0.95);
    // Ranked by AUC, best first; the accuracy is the paper's, at the default threshold.
    const auto by_auc = [](const FeatureScore& a, const FeatureScore& b) { return a.auc > b.auc; };
    EXPECT_TRUE(std::is_sorted(study.singles.begin(), study.singles.end(), by_auc));
    EXPECT_TRUE(std::is_sorted(study.pairs.begin(), study.pairs.end(), by_auc));
    for (const auto* rows : {&study.singles, &study.pairs}) {
        for (const FeatureScore& r : *rows) {
            EXPECT_GE(r.auc, 0.0);
            EXPECT_LE(r.auc, 1.0);
            EXPECT_GE(r.accuracy, 0.0);
            EXPECT_LE(r.accuracy, 1.0);
        }
    }
    // A feature that cannot tell the textures apart orders the patches about as a coin would.
    EXPECT_LT(study.singles.back().auc, 0.75);
    // Forward selection: each step adds one new feature and strictly raises the AUC.
    double previous = study.pairs.front().auc;
    for (std::size_t k = 0; k < study.forward.size(); ++k) {
        const auto& set = study.forward[k].features;
        EXPECT_EQ(set.size(), k + 3);
        EXPECT_EQ(std::set<features::Feature>(set.begin(), set.end()).size(), set.size());
        EXPECT_GT(study.forward[k].auc, previous);
        previous = study.forward[k].auc;
    }
    EXPECT_LE(study.forward.size(), FeatureStudy::kMaxForwardFeatures - 2u);
    // The candidates: the first is where the best pair's forward selection ends; each set
    // once; the suggestion is the one whose best search setting scores lowest.
    ASSERT_FALSE(study.candidates.empty());
    EXPECT_LE(study.candidates.size(), FeatureStudy::kForwardStarts);
    EXPECT_EQ(study.candidates.front().features,
              study.forward.empty() ? study.pairs.front().features : study.forward.back().features);
    ASSERT_LT(study.chosen_candidate, study.candidates.size());
    for (std::size_t c = 0; c < study.candidates.size(); ++c) {
        const auto& set = study.candidates[c].features;
        EXPECT_GE(set.size(), 2u);
        EXPECT_LE(set.size(), static_cast<std::size_t>(FeatureStudy::kMaxForwardFeatures));
        EXPECT_GE(study.candidates[c].search_error_px,
                  study.candidates[study.chosen_candidate].search_error_px);
        for (std::size_t o = 0; o < c; ++o) {
            const auto& other = study.candidates[o].features;
            EXPECT_FALSE(std::is_permutation(set.begin(), set.end(), other.begin(), other.end()))
                << c << " repeats " << o;
        }
    }
    // The search settings are studied with the suggested set.
    EXPECT_EQ(study.search.size(), FeatureStudy::kSearchSettings);
    EXPECT_EQ(study.suggested_features(), study.candidates[study.chosen_candidate].features);
    EXPECT_EQ(study.search.front().mean_error_px,
              study.candidates[study.chosen_candidate].search_error_px);
}

// Frames whose wall has the carpet's mean colour, a little darker in the right half: only
// texture and (in part) brightness tell the two apart, so feature sets differ in the search.
std::vector<LabelledFrame> texture_frames(unsigned first_seed, int count) {
    std::vector<LabelledFrame> out = frames(first_seed, count);
    for (LabelledFrame& f : out) {
        std::mt19937 rng(first_seed);
        std::uniform_int_distribution<int> fleck(-6, 6);
        for (int r = 0; r < f.bgr.rows; ++r) {
            for (int c = 0; c < f.bgr.cols; ++c) {
                if (static_cast<float>(r) > f.boundary_row[static_cast<std::size_t>(c)]) continue;
                const int n = fleck(rng) - (c > f.bgr.cols / 2 ? 12 : 0);
                f.bgr.at<cv::Vec3b>(r, c) =
                    cv::Vec3b(static_cast<std::uint8_t>(70 + n), static_cast<std::uint8_t>(90 + n),
                              static_cast<std::uint8_t>(120 + n));
            }
        }
    }
    return out;
}

TEST(PixelLaser, FeatureStudyChoosesTheCandidateWhoseSearchDoesBest) {
    // Each candidate's score is its own search study's best error: recomputed here for each.
    const auto train = texture_frames(7, 3), test = texture_frames(9, 3);
    std::size_t ticks = 0;
    const FeatureStudy study =
        feature_study(train, test, PixelLaserConfig{}, 1, {}, [&ticks] { ++ticks; });
    EXPECT_EQ(ticks, FeatureStudy::kForwardStarts);  // one per candidate slot
    ASSERT_GE(study.candidates.size(), 2u);
    // On these frames the best pair's path is not the one that searches best, so the choice
    // matters; the suggestion is the lowest.
    EXPECT_NE(study.chosen_candidate, 0u);
    for (const auto& candidate : study.candidates)
        EXPECT_GE(candidate.search_error_px,
                  study.candidates[study.chosen_candidate].search_error_px);
    EXPECT_EQ(study.suggested_features(), study.candidates[study.chosen_candidate].features);
    for (const auto& candidate : study.candidates) {
        PixelLaserConfig with_set;
        with_set.features.features = candidate.features;
        EXPECT_DOUBLE_EQ(search_setting_study(train, test, with_set, 1).front().mean_error_px,
                         candidate.search_error_px);
    }
}

TEST(PixelLaser, FeatureStudyNeedsBothClassesInItsTestFrames) {
    // The AUC compares floor with obstacle patches, so a test set without floor is an error.
    std::vector<LabelledFrame> no_floor = frames(40, 2);
    for (LabelledFrame& f : no_floor)
        std::fill(f.boundary_row.begin(), f.boundary_row.end(), 119.f);
    try {
        (void)feature_study(frames(20, 2), no_floor, PixelLaserConfig{}, 1);
        ADD_FAILURE() << "expected std::invalid_argument";
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "the test frames give no floor patches");
    }
}

TEST(PixelLaser, FeatureStudyKeepsTheAugmentationWhoseSearchDoesBetter) {
    // A given set keeps the test short: the choice is the same for any set.
    const auto train = frames(20, 2), test = frames(30, 2);
    const std::vector<features::Feature> set = {features::Feature::RMean, features::Feature::GVar};
    PixelLaserConfig off, on;
    on.augment_gain = 1.4;
    const FeatureStudy plain = feature_study(train, test, off, 1, set);
    const FeatureStudy augmented = feature_study(train, test, on, 1, set);
    EXPECT_EQ(augmented.augment_gain, 1.4);
    EXPECT_EQ(augmented.train_patches, 5 * plain.train_patches);
    EXPECT_EQ(augmented.test_patches, plain.test_patches);  // the test patches stay as they are
    std::size_t ticks = 0;
    const FeatureStudy chosen =
        feature_study_choosing_augmentation(train, test, on, 1.4, 1, set, [&ticks] { ++ticks; });
    EXPECT_EQ(ticks, 2 * FeatureStudy::kForwardStarts);  // two studies, a given set's slots too
    ASSERT_EQ(chosen.augment_scores.size(), 2u);
    EXPECT_EQ(chosen.augment_scores[0].gain, 1.0);
    EXPECT_EQ(chosen.augment_scores[0].search_error_px, plain.search.front().mean_error_px);
    EXPECT_EQ(chosen.augment_scores[1].gain, 1.4);
    EXPECT_EQ(chosen.augment_scores[1].search_error_px, augmented.search.front().mean_error_px);
    const FeatureStudy& better =
        augmented.search.front().mean_error_px < plain.search.front().mean_error_px ? augmented
                                                                                    : plain;
    EXPECT_EQ(chosen.augment_gain, better.augment_gain);
    EXPECT_EQ(chosen.search.front().mean_error_px, better.search.front().mean_error_px);
    EXPECT_EQ(chosen.pairs.front().auc, better.pairs.front().auc);
    // Gain 1: one study, without augmentation, whatever the config says.
    const FeatureStudy one = feature_study_choosing_augmentation(train, test, on, 1.0, 1, set);
    EXPECT_TRUE(one.augment_scores.empty());
    EXPECT_EQ(one.augment_gain, 1.0);
    EXPECT_EQ(one.search.front().mean_error_px, plain.search.front().mean_error_px);
}

TEST(PixelLaser, FeatureStudyScoresTheSearchSettingsOfAGivenSet) {
    // A set the caller gives replaces the suggestion for the search settings; the feature
    // tables are the same as without it.
    const auto train = frames(20, 1), test = frames(30, 1);
    const std::vector<features::Feature> given = {features::Feature::RMean,
                                                  features::Feature::GVar};
    const FeatureStudy chosen = feature_study(train, test, PixelLaserConfig{}, 1);
    const FeatureStudy study = feature_study(train, test, PixelLaserConfig{}, 1, given);
    EXPECT_EQ(study.suggested_features(), given);
    EXPECT_TRUE(study.candidates.empty());  // nothing to choose between
    EXPECT_EQ(study.pairs.front().features, chosen.pairs.front().features);
    EXPECT_EQ(study.forward.size(), chosen.forward.size());
    PixelLaserConfig with_given;
    with_given.features.features = given;
    const auto expected = search_setting_study(train, test, with_given, 1);
    ASSERT_EQ(study.search.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_EQ(study.search[i].confirm_patches, expected[i].confirm_patches) << i;
        EXPECT_EQ(study.search[i].threshold, expected[i].threshold) << i;
        EXPECT_EQ(study.search[i].snap_radius_px, expected[i].snap_radius_px) << i;
        EXPECT_EQ(study.search[i].mean_error_px, expected[i].mean_error_px) << i;
    }
}

// The study's score of one setting, the slow obvious way: train a model with that setting
// (train_pixellaser measures its raw offset) and search each test frame with it, both ways.
double reference_search_error(const std::vector<LabelledFrame>& a,
                              const std::vector<LabelledFrame>& b, const SearchSettingScore& s,
                              PixelLaserConfig config = {}) {
    config.search.confirm_patches = s.confirm_patches;
    config.knn.threshold = s.threshold;
    config.search.thin_min_contrast = s.thin_min_contrast;
    config.search.side_min_contrast = s.side_min_contrast;
    config.search.snap_radius_px = s.snap_radius_px;
    double sum = 0.0;
    std::size_t rays = 0;
    for (const auto* dir : {&a, &b}) {
        const auto& train = *dir;
        const auto& test = dir == &a ? b : a;
        const PixelLaserModel m = train_pixellaser(train, config, 1);
        const classify::KnnRatioClassifier clf(m.traversable, m.untraversable, m.dims, m.config.knn,
                                               *m.standardization);
        features::PatchFeatureExtractor ex(m.config.features);
        segment::ColumnSearcher searcher(m.config.search);
        for (const LabelledFrame& f : test) {
            ex.prepare(f.bgr);
            segment::Boundary found;
            searcher.search(
                f.bgr, ex, clf,
                segment::evenly_spaced_columns(f.bgr.cols, FeatureStudy::kSearchColumns), found);
            for (std::size_t i = 0; i < found.size(); ++i) {
                const float t = f.boundary_row[static_cast<std::size_t>(found.columns[i])];
                const float r = found.rows[i];
                if (!std::isfinite(t)) continue;  // no true boundary: not scored
                ++rays;
                // No boundary found = floor up to the top row (0).
                sum += std::abs(static_cast<double>(std::isfinite(r) ? r : 0.0f) - t);
            }
        }
    }
    return sum / static_cast<double>(rays);
}

// Floor flecks that look like the wall: a 20 x 24 copy of the wall pasted onto the floor.
std::vector<LabelledFrame> flecked(std::vector<LabelledFrame> frames) {
    for (LabelledFrame& f : frames) {
        f.bgr = f.bgr.clone();
        for (const int x : {25, 95})
            f.bgr(cv::Rect(0, 0, 20, 24)).copyTo(f.bgr(cv::Rect(x, 78, 20, 24)));
    }
    return frames;
}

TEST(PixelLaser, SearchSettingStudyScoresEachSettingAsASearchWould) {
    // Flecks on one half only (on the other they would be learnt as floor).
    const auto a = frames(50, 2), b = flecked(frames(60, 2));
    const auto study = search_setting_study(a, b, PixelLaserConfig{}, 1);
    ASSERT_EQ(study.size(), FeatureStudy::kSearchSettings);
    std::set<std::tuple<int, double, double, double, int>> seen;
    for (std::size_t k = 0; k < study.size(); ++k) {
        const auto& r = study[k];
        seen.insert({r.confirm_patches, r.threshold, r.thin_min_contrast, r.side_min_contrast,
                     r.snap_radius_px});
        if (k > 0) {
            EXPECT_LE(study[k - 1].mean_error_px, r.mean_error_px);  // best first
        }
        EXPECT_EQ(r.rays, 4u * FeatureStudy::kSearchColumns);  // 2 + 2 frames, all with a boundary
        EXPECT_LE(r.missed, r.rays);
        EXPECT_NEAR(r.mean_error_px, reference_search_error(a, b, r), 1e-9)
            << "confirm " << r.confirm_patches << " threshold " << r.threshold << " thin "
            << r.thin_min_contrast << " side " << r.side_min_contrast << " snap "
            << r.snap_radius_px;
    }
    EXPECT_EQ(seen.size(), study.size());  // every setting of the grid once
    // Flecks stop the paper's rule (the first untraversable patch) short of the boundary; a
    // rule that wants two in a row passes them, and the study finds that out.
    EXPECT_GE(study.front().confirm_patches, 2);
    const auto paper = std::find_if(study.begin(), study.end(), [](const auto& r) {
        return r.confirm_patches == 1 && r.threshold == 0.8 && r.thin_min_contrast == 0.0 &&
               r.side_min_contrast == 0.0 && r.snap_radius_px == 10;
    });
    ASSERT_NE(paper, study.end());
    EXPECT_LT(study.front().mean_error_px, paper->mean_error_px);
    EXPECT_THROW(search_setting_study(a, {}, PixelLaserConfig{}, 1), std::invalid_argument);
    // Test frames without a boundary cannot train the way back: scored one way only.
    auto none = frames(70, 1);
    std::fill(none[0].boundary_row.begin(), none[0].boundary_row.end(),
              std::numeric_limits<float>::quiet_NaN());
    const auto one_way = search_setting_study(a, none, PixelLaserConfig{}, 1);
    ASSERT_EQ(one_way.size(), study.size());
    for (const auto& r : one_way) {
        EXPECT_EQ(r.rays, 0u);
        EXPECT_EQ(r.mean_error_px, 0.0);  // nothing to score
        EXPECT_LE(r.spurious, static_cast<std::size_t>(FeatureStudy::kSearchColumns));
    }
}

TEST(PixelLaser, SearchSettingStudyScoresEachSnapRadiusAsASearchWould) {
    // Without the bisection the raw row is only known to a patch (+-10 px), so how far the
    // snap may reach matters; each radius must score as a search with that radius does.
    PixelLaserConfig config;
    config.search.row_step_px = config.search.coarse_step_px;
    const auto a = frames(50, 2), b = frames(60, 2);
    const auto study = search_setting_study(a, b, config, 1);
    ASSERT_EQ(study.size(), FeatureStudy::kSearchSettings);
    std::set<double> errors_of_the_default_rule;
    for (const auto& r : study) {
        if (r.confirm_patches == 1 && r.threshold == 0.8 && r.thin_min_contrast == 0.0 &&
            r.side_min_contrast == 0.0)
            errors_of_the_default_rule.insert(r.mean_error_px);
        if (r.threshold != 0.8) continue;  // the radius dimension, for every confirm
        EXPECT_NEAR(r.mean_error_px, reference_search_error(a, b, r, config), 1e-9)
            << "confirm " << r.confirm_patches << " side " << r.side_min_contrast << " snap "
            << r.snap_radius_px;
    }
    EXPECT_EQ(errors_of_the_default_rule.size(), FeatureStudy::kSnapRadiusGrid.size());
}

TEST(PixelLaser, BadInputIsRejected) {
    const PixelLaserConfig config;
    // One class empty: no frame has a known boundary.
    auto no_boundary = frames(40, 1);
    std::fill(no_boundary[0].boundary_row.begin(), no_boundary[0].boundary_row.end(),
              std::numeric_limits<float>::quiet_NaN());
    EXPECT_THROW(train_pixellaser(no_boundary, config, 1), std::invalid_argument);
    // Mask / boundary of the wrong size.
    auto wrong = frames(41, 1);
    wrong[0].boundary_row.pop_back();
    EXPECT_THROW(train_pixellaser(wrong, config, 1), std::invalid_argument);
    EXPECT_THROW(train_pixellaser({}, config, 1), std::invalid_argument);

    const PixelLaserModel model = train_pixellaser(frames(42, 1), config, 1);
    // A model whose samples come from another feature set.
    PixelLaserModel other = model;
    other.config.features = features::FeatureSet::parse("red_mean,green_mean");
    EXPECT_THROW(PixelLaserScanner(other, testing::scene_camera()), std::invalid_argument);
    // A camera whose horizon leaves no floor in the image.
    CameraModel up = testing::scene_camera();
    up.mounting.pitch_rad = -0.8;
    EXPECT_THROW(PixelLaserScanner(model, up), std::invalid_argument);
    // A camera of another size than the training frames.
    CameraModel big = testing::scene_camera();
    big.width = 320;
    big.cx = 159.5;
    EXPECT_THROW(PixelLaserScanner(model, big), std::invalid_argument);
    // An image of the wrong size.
    PixelLaserScanner scanner(model, testing::scene_camera());
    EXPECT_THROW(scanner.scan(cv::Mat(60, 80, CV_8UC3), 0.0), std::invalid_argument);
    EXPECT_THROW(scanner.patch_score(0, 0), std::invalid_argument);  // before scan()
    PixelLaserConfig bad;
    bad.patches_per_group = 0;
    EXPECT_THROW(bad.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::pipeline
