#include "segment/column_search.hpp"
#include "segment/raw_rays.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "synthetic_scene.hpp"

namespace monoscan::segment {
namespace {

using features::FeatureSet;
using features::PatchFeatureExtractor;

// Classifier trained on patches right above and below the scene's true boundary.
classify::KnnRatioClassifier train_on(const testing::SyntheticScene& scene, int size,
                                      const FeatureSet& set = FeatureSet::paper_default()) {
    PatchFeatureExtractor ex(set);
    ex.prepare(scene.bgr);
    std::vector<float> trav, untrav, f(static_cast<std::size_t>(set.dims()));
    for (int c = size / 2; c + size / 2 < scene.bgr.cols; c += 3) {
        const int b = static_cast<int>(scene.boundary[c]);
        const int x = c - size / 2;
        ex.compute(x, b - size + 1, size, f.data());
        untrav.insert(untrav.end(), f.begin(), f.end());
        ex.compute(x, b + 1, size, f.data());
        trav.insert(trav.end(), f.begin(), f.end());
        ex.compute(x, scene.bgr.rows - size, size, f.data());
        trav.insert(trav.end(), f.begin(), f.end());
    }
    return classify::KnnRatioClassifier(trav, untrav, set.dims(), {.neighbors = 5});
}

// The search's raw-row offset calibrated on the training scene (as train_pixellaser does).
ColumnSearchConfig calibrated(const testing::SyntheticScene& scene,
                              const classify::KnnRatioClassifier& clf, ColumnSearchConfig c) {
    PatchFeatureExtractor ex(FeatureSet::paper_default());
    ex.prepare(scene.bgr);
    std::vector<double> offsets;
    collect_raw_offsets(scene.bgr, scene.boundary, ex, clf, c, 32, offsets);
    EXPECT_GT(offsets.size(), 16u);
    c.raw_offset_px = median_offset(offsets);
    return c;
}

double mean_error(const Boundary& b, const std::vector<float>& truth) {
    double sum = 0.0;
    for (std::size_t i = 0; i < b.size(); ++i) sum += std::abs(b.rows[i] - truth[b.columns[i]]);
    return sum / static_cast<double>(b.size());
}

/// A classifier trained on one synthetic scene and another scene (boundary around row 60 with
/// the given amplitude) prepared for every column: the set-up of the every-column tests.
struct TrainedAndTest {
    explicit TrainedAndTest(double test_amplitude)
        : scene(testing::make_scene(160, 120, 50.0, 10.0, 3)),
          test(testing::make_scene(160, 120, 60.0, test_amplitude, 4)),
          clf(train_on(scene, 20)),
          ex(FeatureSet::paper_default()) {
        ex.prepare(test.bgr);
    }
    testing::SyntheticScene scene, test;
    classify::KnnRatioClassifier clf;
    PatchFeatureExtractor ex;
};

TEST(ColumnSearch, FindsTheKnownBoundaryWithinOnePixel) {
    const auto scene = testing::make_scene(160, 120, 50.0, 10.0, 1);
    const auto test = testing::make_scene(160, 120, 55.0, 12.0, 2);
    const auto clf = train_on(scene, 20);
    PatchFeatureExtractor ex(FeatureSet::paper_default());
    ex.prepare_rows(test.bgr, 100);
    ColumnSearcher searcher(calibrated(scene, clf, {}));
    Boundary b;
    searcher.search(test.bgr, ex, clf, evenly_spaced_columns(160, 16), b);
    ASSERT_EQ(b.size(), 16u);
    for (std::size_t i = 0; i < b.size(); ++i) {
        EXPECT_NEAR(b.rows[i], test.boundary[b.columns[i]], 1.0) << "column " << b.columns[i];
        EXPECT_NEAR(b.raw_rows[i], test.boundary[b.columns[i]], 6.0) << "column " << b.columns[i];
    }
    EXPECT_GT(searcher.classified_patches(), 16u);
}

TEST(ColumnSearch, EveryColumnWithCoarseToFine) {
    TrainedAndTest t(15.0);
    const auto &scene = t.scene, &test = t.test;
    const auto& clf = t.clf;
    auto& ex = t.ex;
    ColumnSearcher searcher(calibrated(scene, clf, {.columns = 0}));
    Boundary b;
    searcher.search(test.bgr, ex, clf, evenly_spaced_columns(160, 0), b);
    ASSERT_EQ(b.size(), 160u);
    EXPECT_LT(mean_error(b, test.boundary), 1.0);
    // Coarse-to-fine classifies far fewer patches than a bottom-up search of every column.
    EXPECT_LT(searcher.classified_patches(), 160u * 6u);
}

// Columns that share a patch left edge (clamped near the sides, or repeated) reuse the answers
// of the same patches: the boundary is the one each column gets alone, with fewer
// classifications.
TEST(ColumnSearch, SharedPatchesAreClassifiedOnce) {
    TrainedAndTest t(15.0);
    const auto &scene = t.scene, &test = t.test;
    const auto& clf = t.clf;
    auto& ex = t.ex;
    ColumnSearcher searcher(calibrated(scene, clf, {}));
    Boundary alone, shared;
    const std::vector<int> columns = {2, 3, 80, 80, 157, 158};  // lefts 0, 0, 70, 70, 140, 140
    std::size_t patches_alone = 0;
    for (const int c : columns) {
        searcher.search(test.bgr, ex, clf, {c}, alone);
        patches_alone += searcher.classified_patches();
        shared.rows.push_back(alone.rows[0]);
    }
    Boundary b;
    searcher.search(test.bgr, ex, clf, columns, b);
    for (std::size_t i = 0; i < columns.size(); ++i) EXPECT_EQ(b.rows[i], shared.rows[i]) << i;
    EXPECT_EQ(2 * searcher.classified_patches(), patches_alone);
}

// The interpolation approximation (off by default) skips the search of in-between columns whose
// coarse neighbours agree; on a smooth boundary it stays close to the full search.
TEST(ColumnSearch, InterpolationBetweenAgreeingNeighbours) {
    TrainedAndTest t(4.0);
    const auto &scene = t.scene, &test = t.test;
    const auto& clf = t.clf;
    auto& ex = t.ex;
    ColumnSearchConfig config = calibrated(scene, clf, {.columns = 0});
    ColumnSearcher exact(config);
    config.interpolate_within_px = 8.0;
    ColumnSearcher approx(config);
    Boundary a, b;
    const auto columns = evenly_spaced_columns(160, 0);
    exact.search(test.bgr, ex, clf, columns, a);
    approx.search(test.bgr, ex, clf, columns, b);
    EXPECT_LT(2 * approx.classified_patches(), exact.classified_patches());
    EXPECT_LT(mean_error(b, test.boundary), 1.5);
    config.interpolate_within_px = -1.0;
    EXPECT_THROW(ColumnSearcher{config}, std::invalid_argument);
}

TEST(ColumnSearch, PatchLeftsAreCentredAndClamped) {
    EXPECT_EQ(patch_left(50, 160, 20), 40);
    EXPECT_EQ(patch_left(3, 160, 20), 0);
    EXPECT_EQ(patch_left(159, 160, 20), 140);
    EXPECT_EQ(patch_lefts({159, 50, 3}, 160, 20), (std::vector<int>{140, 40, 0}));
}

// Features prepared only on the strips of the searched columns give the same boundaries as
// the whole-frame integral (the search asks for exactly those patches).
TEST(ColumnSearch, StripPreparedFeaturesGiveTheSameBoundary) {
    const auto scene = testing::make_scene(160, 120, 50.0, 10.0, 7);
    const auto test = testing::make_scene(160, 120, 58.0, 14.0, 8);
    const auto clf = train_on(scene, 20);
    for (const int count : {16, 0}) {
        const auto columns = evenly_spaced_columns(160, count);
        PatchFeatureExtractor full(FeatureSet::paper_default()), strips(full.feature_set());
        full.prepare(test.bgr);
        strips.prepare_strips(test.bgr, 100, 20, patch_lefts(columns, 160, 20));
        ColumnSearcher searcher(calibrated(scene, clf, {.columns = count}));
        Boundary a, b;
        searcher.search(test.bgr, full, clf, columns, a);
        const std::size_t patches = searcher.classified_patches();
        searcher.search(test.bgr, strips, clf, columns, b);
        EXPECT_EQ(searcher.classified_patches(), patches);
        for (std::size_t i = 0; i < a.size(); ++i) {
            EXPECT_EQ(std::isnan(a.raw_rows[i]), std::isnan(b.raw_rows[i]));
            if (!std::isnan(a.raw_rows[i])) {
                EXPECT_EQ(a.raw_rows[i], b.raw_rows[i]);
            }
            if (!std::isnan(a.rows[i])) {
                EXPECT_EQ(a.rows[i], b.rows[i]);
            }
        }
    }
}

TEST(ColumnSearch, AllFloorGivesNoBoundary) {
    const auto scene = testing::make_scene(160, 120, 50.0, 10.0, 5);
    const auto clf = train_on(scene, 20);
    // A frame of carpet only: take the bottom 60 rows of a scene twice.
    const auto floor_scene = testing::make_scene(160, 240, 10.0, 0.0, 6);
    const cv::Mat floor = floor_scene.bgr.rowRange(120, 240).clone();
    PatchFeatureExtractor ex(FeatureSet::paper_default());
    ex.prepare(floor);
    ColumnSearcher searcher({});
    Boundary b;
    searcher.search(floor, ex, clf, {40, 80}, b);
    EXPECT_TRUE(std::isnan(b.rows[0]));
    EXPECT_TRUE(std::isnan(b.rows[1]));
}

TEST(ColumnSearch, ConfirmRuleHoldsForTheBottomPatch) {
    const auto scene = testing::make_scene(160, 120, 50.0, 10.0, 1);
    auto test = testing::make_scene(160, 120, 55.0, 0.0, 2);
    // A wall-like fleck one patch tall at the bottom of column 80 (the first patch searched).
    test.bgr(cv::Rect(0, 0, 20, 20)).copyTo(test.bgr(cv::Rect(70, 100, 20, 20)));
    const auto clf = train_on(scene, 20);
    PatchFeatureExtractor ex(FeatureSet::paper_default());
    ex.prepare(test.bgr);
    Boundary paper, confirmed;
    ColumnSearcher(calibrated(scene, clf, {.confirm_patches = 1}))
        .search(test.bgr, ex, clf, {80}, paper);
    ColumnSearcher(calibrated(scene, clf, {.confirm_patches = 2}))
        .search(test.bgr, ex, clf, {80}, confirmed);
    // The paper's rule stops at the fleck; two patches in a row are needed to stop with 2.
    EXPECT_GT(paper.raw_rows[0], 100.0f);
    EXPECT_NEAR(confirmed.rows[0], test.boundary[80], 3.0);
}

TEST(ColumnSearch, SnapToEdge) {
    cv::Mat grey(40, 10, CV_8UC1, cv::Scalar(50));
    grey.rowRange(0, 16).setTo(200);  // rows 0..15 obstacle, 16.. floor: boundary row 15
    cv::Mat bgr;
    cv::Mat channels[] = {grey, grey, grey};
    cv::merge(channels, 3, bgr);
    // A grey step is the same edge to both kinds of snap.
    for (const SnapEdge edge : {SnapEdge::grey, SnapEdge::colour}) {
        SCOPED_TRACE(snap_edge_name(edge));
        EXPECT_FLOAT_EQ(snap_to_edge(grey, 5, 19.0f, 6, 10.0, edge), 15.0f);
        EXPECT_FLOAT_EQ(snap_to_edge(grey, 5, 12.0f, 6, 10.0, edge), 15.0f);
        EXPECT_FLOAT_EQ(snap_to_edge(grey, 5, 30.0f, 6, 10.0, edge), 30.0f);   // out of reach
        EXPECT_FLOAT_EQ(snap_to_edge(grey, 5, 14.0f, 6, 500.0, edge), 14.0f);  // too weak
        EXPECT_FLOAT_EQ(snap_to_edge(bgr, 0, 18.0f, 6, 10.0, edge), 15.0f);
        EXPECT_FLOAT_EQ(snap_to_edge(bgr, 5, 14.0f, 6, 149.0, edge), 15.0f);  // 150 per pixel
        EXPECT_FLOAT_EQ(snap_to_edge(bgr, 5, 14.0f, 6, 151.0, edge), 14.0f);
    }
}

TEST(ColumnSearch, SnapToEdgeIsSubPixel) {
    // The obstacle also covers the top 30 % of row 16 (an anti-aliased edge): the edge sits at
    // 15.8 in pixel-centre coordinates, i.e. 0.3 rows below the 15|16 pixel border.
    cv::Mat grey(40, 10, CV_8UC1, cv::Scalar(50));
    grey.rowRange(0, 16).setTo(200);
    grey.row(16).setTo(50 + 0.3 * 150);
    // The row is the edge's pixel row, as the truth counts rows; the edge row its fraction.
    float edge_row = 0.0f;
    EXPECT_EQ(snap_to_edge(grey, 5, 19.0f, 6, 10.0, SnapEdge::grey, &edge_row), 15.0f);
    EXPECT_NEAR(edge_row, 15.3f, 0.15f);
    grey.row(16).setTo(50);
    grey.row(15).setTo(50 + 0.7 * 150);  // now the edge is 0.3 rows above the border
    EXPECT_EQ(snap_to_edge(grey, 5, 19.0f, 6, 10.0, SnapEdge::grey, &edge_row), 15.0f);
    EXPECT_NEAR(edge_row, 14.7f, 0.15f);
    cv::Mat bgr;
    cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
    EXPECT_EQ(snap_to_edge(bgr, 5, 19.0f, 6, 10.0, SnapEdge::colour, &edge_row), 15.0f);
    EXPECT_NEAR(edge_row, 14.7f, 0.15f);
    // Nothing to snap to: both are the row given.
    EXPECT_EQ(snap_to_edge(grey, 5, 19.0f, 6, 500.0, SnapEdge::grey, &edge_row), 19.0f);
    EXPECT_EQ(edge_row, 19.0f);
}

TEST(ColumnSearch, ColourSnapFindsTheEdgeBetweenSurfacesOfOneBrightness) {
    // A beige wall (B 70, G 100, R 120) over a grey floor of the same grey level (103): the
    // grey image has no edge there, the colours do.
    cv::Mat bgr(40, 10, CV_8UC3, cv::Scalar(103, 103, 103));
    bgr.rowRange(0, 16).setTo(cv::Scalar(70, 100, 120));
    EXPECT_FLOAT_EQ(snap_to_edge(bgr, 5, 19.0f, 6, 10.0, SnapEdge::grey), 19.0f);
    EXPECT_FLOAT_EQ(snap_to_edge(bgr, 5, 19.0f, 6, 10.0, SnapEdge::colour), 15.0f);
}

// Slow, obvious reference of the snap's edge strength between rows r and r + 1: with d the mean
// of rows r - 1, r minus the mean of rows r + 1, r + 2 over columns x - 2 .. x + 2 per channel,
// the root mean square of d over B, G and R (colour), or |d| of the grey level (BT.601).
double edge_reference(const cv::Mat& bgr, int x, int r, SnapEdge edge) {
    const int c0 = std::max(0, x - 2), c1 = std::min(bgr.cols - 1, x + 2);
    const cv::Scalar d = cv::mean(bgr(cv::Rect(c0, r - 1, c1 - c0 + 1, 2))) -
                         cv::mean(bgr(cv::Rect(c0, r + 1, c1 - c0 + 1, 2)));
    if (edge == SnapEdge::grey) return std::abs(0.114 * d[0] + 0.587 * d[1] + 0.299 * d[2]);
    return std::sqrt((d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) / 3.0);
}

TEST(ColumnSearch, SnapPrefersTheNearerOfTwoEdgesUnlessTheFarOneIsClearlyStronger) {
    // Floor 50; an obstacle of 130 above row 16 (edge 15, strength 80); a brighter band from
    // row 28 on below it (edge 27): the classifier's row 19 is 4 rows from the first, 8 from
    // the second. Weighted by exp(-d^2 / (2 * 10^2)): 80 * 0.92 = 74 against g * 0.73.
    const auto snapped = [](int band) {
        cv::Mat grey(48, 10, CV_8UC1, cv::Scalar(50));
        grey.rowRange(0, 16).setTo(130);
        grey.rowRange(28, 48).setTo(50 + band);
        return snap_to_edge(grey, 5, 19.0f, 10, 10.0, SnapEdge::grey);
    };
    EXPECT_FLOAT_EQ(snapped(90), 15.0f);   // stronger (90 > 80), but not by enough: the near one
    EXPECT_FLOAT_EQ(snapped(110), 27.0f);  // 110 * 0.73 = 80 > 74: the far one
    // Without the band the obstacle's edge is the only one.
    EXPECT_FLOAT_EQ(snapped(0), 15.0f);
}

TEST(ColumnSearch, SnapPicksTheWeightedStrongestEdgeOfAReference) {
    // Smoothed colour noise over a colour step (rows 60 on): edges of many strengths and
    // directions. For each start row the snap must land within half a row (its sub-pixel
    // step) of the reference's strongest edge (a peak of the strength inside the window) once
    // weighted by its distance (a Gaussian, sigma the radius) among those that reach the
    // threshold, or stay put when none does.
    cv::Mat noise(120, 60, CV_8UC3);
    cv::RNG rng(7);
    rng.fill(noise, cv::RNG::UNIFORM, cv::Scalar::all(100), cv::Scalar::all(140));
    noise.rowRange(60, 120) += cv::Scalar(12, 10, 6);
    cv::Mat bgr;
    cv::GaussianBlur(noise, bgr, cv::Size(0, 0), 1.5);
    const int radius = 8;
    const double min_gradient = 4.0;
    for (const SnapEdge edge : {SnapEdge::grey, SnapEdge::colour}) {
        SCOPED_TRACE(snap_edge_name(edge));
        int snapped = 0, stayed = 0;
        for (const int x : {0, 1, 17, 30, 58, 59}) {
            for (int row = 0; row < bgr.rows; row += 3) {
                double best = -1.0;
                int best_r = row;
                const int lo = std::max(1, row - radius), hi = std::min(bgr.rows - 3, row + radius);
                for (int r = lo; r <= hi; ++r) {
                    const double g = edge_reference(bgr, x, r, edge);
                    if (g < min_gradient) continue;
                    // A peak inside the window (the window's ends compare with one side only).
                    if ((r > lo && edge_reference(bgr, x, r - 1, edge) > g + 1e-9) ||
                        (r < hi && edge_reference(bgr, x, r + 1, edge) > g + 1e-9))
                        continue;
                    const double w =
                        g * std::exp(-double((r - row) * (r - row)) / (2.0 * radius * radius));
                    if (w > best + 1e-9 || (std::abs(w - best) <= 1e-9 &&
                                            std::abs(r - row) < std::abs(best_r - row))) {
                        best = w;
                        best_r = r;
                    }
                }
                const float got =
                    snap_to_edge(bgr, x, static_cast<float>(row), radius, min_gradient, edge);
                SCOPED_TRACE("x " + std::to_string(x) + " row " + std::to_string(row));
                if (best < 0.0) {
                    EXPECT_FLOAT_EQ(got, static_cast<float>(row));
                    ++stayed;
                } else {
                    EXPECT_NEAR(got, best_r, 0.5 + 1e-4);
                    ++snapped;
                }
            }
        }
        EXPECT_GT(snapped, 20);  // both branches are exercised
        EXPECT_GT(stayed, 20);
    }
}

TEST(ColumnSearch, ThinBarContrastMeasuresAThinVerticalStripe) {
    cv::Mat grey(40, 40, CV_8UC1, cv::Scalar(100));
    grey(cv::Rect(20, 5, 3, 20)).setTo(60);  // a dark bar 3 px wide, columns 20..22, rows 5..24
    // Over the bar's rows, every column of it is 40 below both sides.
    for (const int x : {20, 21, 22}) EXPECT_DOUBLE_EQ(thin_bar_contrast(grey, x, 5, 20, 8), 40.0);
    // A bar has to contain the column: next to it there is none on uniform floor.
    EXPECT_DOUBLE_EQ(thin_bar_contrast(grey, 18, 5, 20, 8), 0.0);
    EXPECT_DOUBLE_EQ(thin_bar_contrast(grey, 24, 5, 20, 8), 0.0);
    // Over rows half on the bar, the column means (and so the contrast) are halved.
    EXPECT_DOUBLE_EQ(thin_bar_contrast(grey, 21, 15, 20, 8), 20.0);
    // Wider than max_width: not thin, nor is any part of it.
    for (const int x : {20, 21, 22}) EXPECT_DOUBLE_EQ(thin_bar_contrast(grey, x, 5, 20, 2), 0.0);
    // A step edge is not a bar.
    cv::Mat step(30, 40, CV_8UC1, cv::Scalar(100));
    step.colRange(20, 40).setTo(180);
    for (int x = 0; x < 40; ++x) EXPECT_DOUBLE_EQ(thin_bar_contrast(step, x, 0, 30, 8), 0.0) << x;
    // At the image's sides the bars without room for their sides are skipped; rows are clipped.
    cv::Mat edge(30, 40, CV_8UC1, cv::Scalar(100));
    edge.col(0).setTo(200);
    edge.col(39).setTo(200);
    EXPECT_DOUBLE_EQ(thin_bar_contrast(edge, 0, 0, 30, 8), 0.0);
    EXPECT_DOUBLE_EQ(thin_bar_contrast(edge, 39, 20, 30, 8), 0.0);
    // BGR gives the grey image's value (BT.601 weights).
    cv::Mat bgr;
    cv::Mat channels[] = {grey, grey, grey};
    cv::merge(channels, 3, bgr);
    EXPECT_NEAR(thin_bar_contrast(bgr, 21, 5, 20, 8), 40.0, 1e-9);
}

// The plain loop over every bar [a, a + w) that contains column x (the definition in the
// header), from the column means of rows [top, top + height) of a grey image.
double bar_contrast_reference(const cv::Mat& grey, int x, int top, int height, int max_width) {
    const int side = 3;
    std::vector<double> m(static_cast<std::size_t>(grey.cols));
    for (int c = 0; c < grey.cols; ++c) {
        double sum = 0.0;
        for (int r = top; r < top + height; ++r) sum += grey.at<std::uint8_t>(r, c);
        m[static_cast<std::size_t>(c)] = sum / height;
    }
    const auto at = [&](int c) { return m[static_cast<std::size_t>(c)]; };
    double best = 0.0;
    for (int w = 1; w <= max_width; ++w) {
        for (int a = x - w + 1; a <= x; ++a) {
            if (a - side < 0 || a + w + side > grey.cols) continue;
            double side_lo = 1e9, side_hi = -1e9, bar_lo = 1e9, bar_hi = -1e9;
            for (int k = 1; k <= side; ++k) {
                for (const int c : {a - k, a + w - 1 + k}) {
                    side_lo = std::min(side_lo, at(c));
                    side_hi = std::max(side_hi, at(c));
                }
            }
            for (int c = a; c < a + w; ++c) {
                bar_lo = std::min(bar_lo, at(c));
                bar_hi = std::max(bar_hi, at(c));
            }
            best = std::max({best, bar_lo - side_hi, side_lo - bar_hi});
        }
    }
    return best;
}

TEST(ColumnSearch, ThinBarContrastIsThePlainLoopOverBars) {
    // Random grey columns, bright and dark bars of every width up to the largest allowed and
    // beyond it, up to the image's sides.
    cv::Mat grey(8, 120, CV_8UC1);
    cv::RNG rng(11);
    rng.fill(grey, cv::RNG::UNIFORM, 90, 140);
    int x0 = 1;
    for (const int w : {1, 2, 3, 5, 8, 13, 32, 40}) {
        grey.colRange(x0, std::min(grey.cols, x0 + w)).setTo(w % 2 ? 20 : 230);
        x0 += w + 2;
        if (x0 >= grey.cols) break;
    }
    int bars = 0;
    for (const int max_width : {1, 2, 4, 8, 31, ColumnSearchConfig::kMaxThinWidthPx}) {
        for (int x = 0; x < grey.cols; ++x) {
            const double expected = bar_contrast_reference(grey, x, 1, 6, max_width);
            ASSERT_EQ(thin_bar_contrast(grey, x, 1, 6, max_width), expected)
                << "x " << x << " max_width " << max_width;
            bars += expected > 50.0;
        }
    }
    EXPECT_GT(bars, 80);  // the bars were seen
}

TEST(ColumnSearch, ColumnGreySumsGiveTheReferenceContrast) {
    // Noisy colour frames with a few bars of different widths and contrasts.
    const auto frame = [](std::uint64_t seed, int dark_bar) {
        cv::Mat bgr(60, 90, CV_8UC3);
        cv::RNG rng(seed);
        rng.fill(bgr, cv::RNG::UNIFORM, cv::Scalar(60, 70, 80), cv::Scalar(140, 150, 160));
        bgr(cv::Rect(dark_bar, 10, 2, 40)).setTo(cv::Scalar(20, 25, 30));
        bgr(cv::Rect(50, 0, 5, 60)).setTo(cv::Scalar(230, 220, 210));
        return bgr;
    };
    // One object for two frames (the sums are reused) and a grey one; the rows are summed
    // lazily from the bottom up, so the queries go from low to high rows and back.
    // Two more BGR frames through an extractor's grey rows (the search's way: converted once for
    // its Laws features and the sums alike), the extractor prepared for the bottom rows only.
    ColumnGreySums sums;
    cv::Mat grey;
    cv::cvtColor(frame(7, 70), grey, cv::COLOR_BGR2GRAY);
    features::PatchFeatureExtractor extractor(
        features::FeatureSet{{features::parse_feature("laws_l3l3_var")}, 1});
    const cv::Mat frames[] = {frame(5, 20), frame(6, 30), grey, frame(8, 40), frame(9, 60)};
    for (std::size_t k = 0; k < std::size(frames); ++k) {
        const cv::Mat& image = frames[k];
        if (k < 3) {
            sums.prepare(image);
        } else {
            extractor.prepare_rows(image, 50);
            sums.prepare(extractor);
        }
        int bars = 0;
        for (const int max_width : {1, 3, 8}) {
            for (int x = 0; x < 90; ++x) {
                for (const int top : {45, 17, 40, 0, -5}) {
                    const double slow = thin_bar_contrast(image, x, top, 20, max_width);
                    ASSERT_EQ(sums.thin_bar_contrast(x, top, 20, max_width), slow)
                        << x << " " << top << " " << max_width;
                    bars += slow > 30.0;
                    // The search's test, decided from bounds and an early stop: at, just
                    // above and below the contrast itself, and at the thresholds in use.
                    for (const double t : {slow, std::nextafter(slow, 1e9),
                                           std::nextafter(slow, -1e9), 0.0, 6.0, 12.0, 40.0}) {
                        ASSERT_EQ(sums.thin_bar_reaches(x, top, 20, max_width, t), slow >= t)
                            << x << " " << top << " " << max_width << " " << t;
                    }
                }
            }
        }
        EXPECT_GT(bars, 10);  // the bars were seen
        if (k >= 3) {
            cv::Mat want;
            cv::cvtColor(image, want, cv::COLOR_BGR2GRAY);
            EXPECT_EQ(cv::norm(extractor.grey_rows_from(0), want, cv::NORM_INF), 0.0);
        }
    }
    EXPECT_THROW(sums.prepare(cv::Mat(4, 4, CV_32F)), std::invalid_argument);
}

TEST(ColumnSearch, RunningColumnSumsArePlainSumsOverTheRows) {
    cv::Mat bgr(50, 30, CV_8UC3);
    cv::RNG(9).fill(bgr, cv::RNG::UNIFORM, cv::Scalar::all(0), cv::Scalar::all(256));
    RunningColumnSums sums;
    sums.prepare(bgr);
    // Lazily summed from the bottom up, so the queries go low, high, low again; each value of
    // each row (3 channels per column) against a plain loop over the rows [row, 50).
    for (const int row : {50, 45, 30, 0, 12, 49}) {
        const std::int32_t* got = sums.sums_from(row);
        for (int v = 0; v < 30 * 3; ++v) {
            std::int32_t want = 0;
            for (int r = row; r < 50; ++r) want += bgr.ptr<std::uint8_t>(r)[v];
            ASSERT_EQ(got[v], want) << row << " " << v;
        }
    }
    EXPECT_THROW(sums.prepare(cv::Mat(4, 4, CV_32F)), std::invalid_argument);
}

TEST(ColumnSearch, ThinBarsStopTheSearchAtALeg) {
    const auto scene = testing::make_scene(160, 120, 50.0, 10.0, 1);
    auto test = testing::make_scene(160, 120, 40.0, 0.0, 2);
    // A dark leg 4 px wide standing on the floor at columns 79..82 down to row 89: too thin
    // for the 20x20 patches to see.
    test.bgr(cv::Rect(79, 41, 4, 49)).setTo(cv::Scalar(30, 30, 30));
    const auto clf = train_on(scene, 20);
    PatchFeatureExtractor ex(FeatureSet::paper_default());
    ex.prepare(test.bgr);
    // The synthetic carpet's pixels vary by +-45 grey levels, so its 20-row column means vary by
    // about 6: a threshold well above that, well below the leg's ~65.
    const ColumnSearchConfig off = calibrated(scene, clf, {});
    ColumnSearchConfig on = off;
    on.thin_min_contrast = 30.0;
    Boundary without, with;
    ColumnSearcher(off).search(test.bgr, ex, clf, {40, 80, 120}, without);
    ColumnSearcher(on).search(test.bgr, ex, clf, {40, 80, 120}, with);
    EXPECT_LT(without.rows[1], 60.0f);      // ran past the leg to the wall
    EXPECT_NEAR(with.rows[1], 89.0f, 3.0);  // the leg's last row
    // Away from the leg nothing changes.
    EXPECT_EQ(with.rows[0], without.rows[0]);
    EXPECT_EQ(with.rows[2], without.rows[2]);
    EXPECT_NEAR(with.rows[0], test.boundary[40], 3.0);
}

// A floor scene (wall above row 40) with a box of wall texture standing on the floor at
// columns 86..125, rows 50..89.
testing::SyntheticScene scene_with_box(unsigned seed) {
    auto scene = testing::make_scene(160, 120, 40.0, 0.0, seed);
    scene.bgr(cv::Rect(86, 0, 40, 40)).copyTo(scene.bgr(cv::Rect(86, 50, 40, 40)));
    for (int c = 86; c < 126; ++c) scene.boundary[static_cast<std::size_t>(c)] = 89.0f;
    return scene;
}

// The side-edge tests' classifier: 1-NN over the RGB means of the 20x20 patches added.
struct RgbMeanSamples {
    const FeatureSet set = FeatureSet::parse("red_mean,green_mean,blue_mean");
    PatchFeatureExtractor ex{set};
    std::vector<float> trav, untrav;
    explicit RgbMeanSamples(const cv::Mat& bgr) { ex.prepare(bgr); }
    void add(int x, int y, bool traversable) {
        std::vector<float> f(3);
        ex.compute(x, y, 20, f.data());
        auto& dst = traversable ? trav : untrav;
        dst.insert(dst.end(), f.begin(), f.end());
    }
    classify::KnnRatioClassifier classifier() const {
        return classify::KnnRatioClassifier(trav, untrav, 3, {.neighbors = 1});
    }
};

// The box scene of another seed searched at `columns` with the default config and with `on`
// (a rule beyond the paper on). The scanner's strips hold only the columns' own patches, so
// patches moved beside an edge are summed directly (compute_direct): the same rows.
struct BoxSearches {
    testing::SyntheticScene test = scene_with_box(2);
    Boundary without, with;
    BoxSearches(const RgbMeanSamples& samples, const ColumnSearchConfig& on,
                const std::vector<int>& columns) {
        const classify::KnnRatioClassifier clf = samples.classifier();
        PatchFeatureExtractor ex(samples.set);
        ex.prepare(test.bgr);
        ColumnSearcher(ColumnSearchConfig{}).search(test.bgr, ex, clf, columns, without);
        ColumnSearcher(on).search(test.bgr, ex, clf, columns, with);
        PatchFeatureExtractor strips(samples.set);
        strips.prepare_strips(test.bgr, 100, 20, patch_lefts(columns, 160, 20));
        Boundary from_strips;
        ColumnSearcher(on).search(test.bgr, strips, clf, columns, from_strips);
        EXPECT_EQ(from_strips.rows, with.rows);
    }
};

TEST(ColumnSearch, SideEdgesLetABeamPassBesideABox) {
    // Trained as PixelLaser 2.1 samples: patches centred on each column just above and below
    // its true boundary. Centred on the box's first columns, the obstacle patches hold the
    // box's side with floor beside it, so a patch holding part of the box is called obstacle.
    const auto train = scene_with_box(1);
    RgbMeanSamples samples(train.bgr);
    for (int c = 10; c + 10 < 160; c += 2) {
        const int b = static_cast<int>(train.boundary[static_cast<std::size_t>(c)]);
        samples.add(c - 10, b - 19, false);
        samples.add(c - 10, 100, true);  // the floor at the bottom of the frame
    }
    // Beams: on the floor far from the box, 3 px beside its side, 1 px beside it (the edge
    // is at the beam: left alone), on the box.
    const BoxSearches b(samples, {.side_min_contrast = 30.0}, {40, 83, 84, 106});
    // Without side edges it stops at the box's foot, far short of the wall (row 40); the beam's
    // own columns show no edge there, so the snap lands on some edge of the floor's texture.
    EXPECT_NEAR(b.without.raw_rows[1], 89.0f, 10.0);
    EXPECT_GT(b.without.rows[1], 70.0f);
    EXPECT_NEAR(b.with.rows[1], 40.0f, 1.0);  // the beam's own column: floor up to the wall
    EXPECT_EQ(b.with.rows[2], b.without.rows[2]);
    EXPECT_NEAR(b.with.rows[3], 89.0f, 1.0);  // on the box it still stops at its foot
    EXPECT_EQ(b.with.rows[0], b.without.rows[0]);
    EXPECT_NEAR(b.with.rows[0], 40.0f, 1.0);
}

TEST(ColumnSearch, BeamEdgesStopABeamJustInsideABox) {
    // Trained so that a patch holding at most half a patch of the box's side reads as floor
    // (as a straddling patch's mixed colours do): every patch position along the box's rows.
    RgbMeanSamples samples(scene_with_box(1).bgr);
    for (int x = 0; x + 20 <= 160; ++x) {
        const int box_columns = std::max(0, std::min(x + 19, 125) - std::max(x, 86) + 1);
        samples.add(x, 70, box_columns <= 10);
        samples.add(x, 21, false);  // the wall above the floor
    }
    // Beams: on the box's first column (its centred patch holds 10 box columns), on the floor
    // just beside it, on the floor far from it, on the box's last column.
    const std::vector<int> columns = {86, 85, 40, 125};
    const BoxSearches b(samples, {.beam_edges = true}, columns);
    EXPECT_NEAR(b.without.rows[0], 40.0f, 4.0);  // ran past the box to the wall
    EXPECT_NEAR(b.with.rows[0], 89.0f, 1.0);     // the box's foot: the beam's own column
    EXPECT_NEAR(b.with.rows[1], 40.0f, 1.0);     // beside it the floor reaches the wall
    EXPECT_EQ(b.with.rows[1], b.without.rows[1]);
    EXPECT_EQ(b.with.rows[2], b.without.rows[2]);
    EXPECT_NEAR(b.with.rows[3], 89.0f, 1.0);  // the last column: the edge on the other side
    // An edge weaker than the snap's threshold is no edge.
    const BoxSearches weak(samples, {.snap_min_gradient = 1000.0, .beam_edges = true}, columns);
    EXPECT_EQ(weak.with.raw_rows, b.without.raw_rows);
}

// The floor scene with a leg of wall texture at columns 86..89 standing on the floor (foot at
// row 89) in front of a dark box (wall texture at a quarter, columns 90..125): the leg's far
// edge, against the box, is stronger than its near edge against the floor.
testing::SyntheticScene scene_with_leg_before_dark_box(unsigned seed) {
    auto scene = scene_with_box(seed);
    cv::Mat box = scene.bgr(cv::Rect(90, 50, 36, 40));
    box *= 0.25;  // all of the box but its first 4 columns, which are the leg
    return scene;
}

TEST(ColumnSearch, SideEdgesMoveToTheObstaclesNearerEdge) {
    // Trained on every patch position along the leg's and box's rows: a patch is an obstacle
    // when it holds any column of them; and on the wall just above the floor elsewhere.
    RgbMeanSamples samples(scene_with_leg_before_dark_box(1).bgr);
    for (int x = 0; x + 20 <= 160; ++x) {
        samples.add(x, 70, x + 19 < 86 || x > 125);
        samples.add(x, 21, false);  // the wall above the floor
    }
    const classify::KnnRatioClassifier clf = samples.classifier();
    const auto test = scene_with_leg_before_dark_box(2);
    PatchFeatureExtractor ex(samples.set);
    ex.prepare(test.bgr);
    ColumnSearchConfig on{};
    on.side_min_contrast = 30.0;
    // A beam 3 px beside the leg: its patch holds the leg and some of the box. The strongest
    // edge is the leg's far one; a patch ending there still holds the leg. The patch ending at
    // the leg's near edge is floor, and the beam goes on to the wall.
    const std::vector<int> columns = {83};
    Boundary without, with;
    ColumnSearcher(ColumnSearchConfig{}).search(test.bgr, ex, clf, columns, without);
    ColumnSearcher(on).search(test.bgr, ex, clf, columns, with);
    // Without side edges (and with the strongest edge) the search stops at the leg's foot or
    // below it (the beam's column has no edge there to snap to), far short of the wall.
    EXPECT_GT(without.rows[0], 85.0f);
    EXPECT_LT(without.rows[0], 105.0f);
    EXPECT_NEAR(with.rows[0], 40.0f, 4.0);  // floor up to the wall (the floor's top)
}

// A floor unlike the training carpet (in colour nearer the wall) makes the search stop at
// once; with floor references the bottom patch rows of the frame itself join the floor
// samples, and the search finds the wall. (Colour means only, so that "nearer" is plain.)
TEST(ColumnSearch, FloorReferencesLearnTheFrameFloor) {
    const FeatureSet means = FeatureSet::parse("red_mean,green_mean");
    const auto scene = testing::make_scene(160, 120, 50.0, 10.0, 11);
    const auto clf = train_on(scene, 20, means);
    auto test = testing::make_scene(160, 160, 60.0, 0.0, 12);
    std::mt19937 rng(13);
    std::uniform_int_distribution<int> noise(-20, 20);
    for (int r = 61; r < 160; ++r)
        for (int c = 0; c < 160; ++c) {
            const int n = noise(rng);
            test.bgr.at<cv::Vec3b>(r, c) =
                cv::Vec3b(static_cast<std::uint8_t>(120 + n), static_cast<std::uint8_t>(140 + n),
                          static_cast<std::uint8_t>(175 + n));
        }
    const std::vector<int> columns = evenly_spaced_columns(160, 16);
    PatchFeatureExtractor ex(means);
    Boundary without, with;
    ex.prepare_strips(test.bgr, 140, 20, patch_lefts(columns, 160, 20));
    ColumnSearcher(ColumnSearchConfig{}).search(test.bgr, ex, clf, columns, without);
    ex.prepare_strips(test.bgr, 140, 20, patch_lefts(columns, 160, 20));
    ColumnSearcher(ColumnSearchConfig{.floor_reference_rows = 3})
        .search(test.bgr, ex, clf, columns, with);
    for (std::size_t i = 0; i < columns.size(); ++i) {
        EXPECT_GT(without.rows[i], 140.0f) << columns[i];
        EXPECT_NEAR(with.rows[i], test.boundary[columns[i]], 3.0f) << columns[i];
    }
    EXPECT_THROW(ColumnSearcher({.floor_reference_rows = -1}), std::invalid_argument);
    EXPECT_THROW(
        ColumnSearcher({.floor_reference_rows = ColumnSearchConfig::kMaxReferenceRows + 1}),
        std::invalid_argument);
}

// A box at the robot's feet (wall texture over the bottom 60 rows of columns 0-79) is a
// confident obstacle: its patches give no floor references, so the columns on it still stop
// at the bottom, and the others find the wall. (Taken as references, the box's patches would
// be 6 of the 9 the cap keeps, and the box would count as floor.)
TEST(ColumnSearch, FloorReferencesLeaveOutABoxAtTheRobotsFeet) {
    const auto scene = testing::make_scene(160, 120, 50.0, 10.0, 14);
    const auto clf = train_on(scene, 20);
    auto test = testing::make_scene(160, 160, 60.0, 0.0, 15);
    test.bgr(cv::Rect(0, 0, 80, 60)).copyTo(test.bgr(cv::Rect(0, 100, 80, 60)));
    const std::vector<int> columns = evenly_spaced_columns(160, 8);
    PatchFeatureExtractor ex(FeatureSet::paper_default());
    ex.prepare(test.bgr);
    Boundary with;
    ColumnSearcher(ColumnSearchConfig{.floor_reference_rows = 3})
        .search(test.bgr, ex, clf, columns, with);
    for (std::size_t i = 0; i < columns.size(); ++i) {
        if (columns[i] < 80) {
            EXPECT_GT(with.rows[i], 140.0f) << columns[i];
        } else if (columns[i] >= 100) {
            EXPECT_NEAR(with.rows[i], test.boundary[columns[i]], 3.0f) << columns[i];
        }
    }
}

// A test frame whose floor brightens toward the far wall (light from a window behind it):
// the carpet's colours times a gain from 1 at the bottom row to `far_gain` at the wall's foot.
testing::SyntheticScene scene_lit_toward_the_wall(double far_gain, double amplitude,
                                                  unsigned seed) {
    const int height = 240;
    auto test = testing::make_scene(160, height, 40.0, amplitude, seed);
    std::mt19937 rng(seed + 1);
    std::uniform_int_distribution<int> noise(-20, 20);
    for (int c = 0; c < 160; ++c) {
        const int foot = static_cast<int>(test.boundary[static_cast<std::size_t>(c)]) + 1;
        for (int r = foot; r < height; ++r) {
            const double gain = 1.0 + (far_gain - 1.0) * (height - 1 - r) / (height - 1.0 - foot);
            const int n = noise(rng);
            const auto level = [&](int v) {
                return static_cast<std::uint8_t>(std::clamp(std::lround(v * gain) + n, 0L, 255L));
            };
            test.bgr.at<cv::Vec3b>(r, c) = cv::Vec3b(level(70), level(90), level(120));
        }
    }
    return test;
}

// Without references beyond the bottom rows the search stops where the brightening floor has
// become more like the wall than like the training carpet. The floor the columns passed below
// that row, already brighter than the carpet, joins the references, and the searches go on
// to the wall. (Colour means only, so that "nearer" is plain.)
TEST(ColumnSearch, GrownFloorReferencesFollowTheFloorsLight) {
    const FeatureSet means = FeatureSet::parse("red_mean,green_mean");
    const auto clf = train_on(testing::make_scene(160, 120, 50.0, 10.0, 16), 20, means);
    const auto test = scene_lit_toward_the_wall(1.5, 0.0, 17);
    const std::vector<int> columns = evenly_spaced_columns(160, 8);
    PatchFeatureExtractor ex(means);
    ex.prepare(test.bgr);
    const ColumnSearchConfig bottom_rows{.floor_reference_rows = 3};
    ColumnSearchConfig grown = bottom_rows;
    grown.grow_floor_references = true;
    ColumnSearchConfig grown_alone{};  // without the bottom rows' references
    grown_alone.grow_floor_references = true;
    Boundary without, with, alone;
    ColumnSearcher(bottom_rows).search(test.bgr, ex, clf, columns, without);
    ColumnSearcher(grown).search(test.bgr, ex, clf, columns, with);
    ColumnSearcher(grown_alone).search(test.bgr, ex, clf, columns, alone);
    for (std::size_t i = 0; i < columns.size(); ++i) {
        EXPECT_GT(without.rows[i], test.boundary[columns[i]] + 15.0f) << columns[i];  // short
        EXPECT_NEAR(with.rows[i], test.boundary[columns[i]], 2.0f) << columns[i];
        EXPECT_NEAR(alone.rows[i], test.boundary[columns[i]], 2.0f) << columns[i];
    }
}

// Grown references only add floor samples: a decision can only turn to floor, so no ray of
// the coarse grid's columns gets shorter (NaN, floor to the top, counts as the longest), on
// frames lit in several ways and with the rules beyond the paper on.
TEST(ColumnSearch, GrownFloorReferencesOnlyLengthenRays) {
    const FeatureSet means = FeatureSet::parse("red_mean,green_mean");
    const auto clf = train_on(testing::make_scene(160, 120, 50.0, 10.0, 19), 20, means);
    const std::vector<int> columns = evenly_spaced_columns(160, 8);  // all on the coarse grid
    int longer = 0;
    for (const double far_gain : {1.0, 1.3, 1.5, 1.8}) {
        for (const unsigned seed : {20u, 21u}) {
            const auto test = scene_lit_toward_the_wall(far_gain, 25.0, seed);
            PatchFeatureExtractor ex(means);
            ex.prepare(test.bgr);
            ColumnSearchConfig base{.confirm_patches = 2,
                                    .thin_min_contrast = 6.0,
                                    .side_min_contrast = 6.0,
                                    .beam_edges = true,
                                    .floor_reference_rows = 2};
            ColumnSearchConfig grown = base;
            grown.grow_floor_references = true;
            Boundary without, with;
            ColumnSearcher(base).search(test.bgr, ex, clf, columns, without);
            ColumnSearcher(grown).search(test.bgr, ex, clf, columns, with);
            for (std::size_t i = 0; i < columns.size(); ++i) {
                const float a = without.raw_rows[i], b = with.raw_rows[i];
                if (std::isnan(b)) continue;
                EXPECT_FALSE(std::isnan(a)) << far_gain << " " << columns[i];
                EXPECT_LE(b, a) << far_gain << " " << columns[i];
                if (b < a) ++longer;
            }
        }
    }
    EXPECT_GT(longer, 0);  // and some did get longer
}

TEST(ColumnSearch, BadInputIsRejected) {
    EXPECT_THROW(ColumnSearcher({.row_step_px = 0}), std::invalid_argument);
    EXPECT_THROW(ColumnSearcher({.patch_size = 20, .coarse_step_px = 30}), std::invalid_argument);
    EXPECT_THROW(ColumnSearcher({.thin_min_contrast = -1.0}), std::invalid_argument);
    EXPECT_THROW(ColumnSearcher({.side_min_contrast = -1.0}), std::invalid_argument);
    EXPECT_THROW(ColumnSearcher({.thin_max_width_px = 0}), std::invalid_argument);
    EXPECT_THROW(ColumnSearcher({.thin_max_width_px = ColumnSearchConfig::kMaxThinWidthPx + 1}),
                 std::invalid_argument);
    EXPECT_THROW(evenly_spaced_columns(0, 3), std::invalid_argument);
    const auto scene = testing::make_scene(64, 48, 25.0, 2.0, 7);  // patches fit around b
    const auto clf = train_on(scene, 20);
    PatchFeatureExtractor other(FeatureSet::parse("red_mean"));
    other.prepare(scene.bgr);
    ColumnSearcher searcher({});
    Boundary b;
    EXPECT_THROW(searcher.search(scene.bgr, other, clf, {10}, b), std::invalid_argument);
    PatchFeatureExtractor ex(FeatureSet::paper_default());
    ex.prepare(scene.bgr);
    EXPECT_THROW(searcher.search(scene.bgr, ex, clf, {64}, b), std::invalid_argument);
    // Side and beam edges measure colour edges: a grey frame is refused, not misread.
    cv::Mat grey;
    cv::cvtColor(scene.bgr, grey, cv::COLOR_BGR2GRAY);
    EXPECT_NO_THROW(searcher.search(grey, ex, clf, {10}, b));  // the grey snap is defined
    EXPECT_THROW(ColumnSearcher({.beam_edges = true}).search(grey, ex, clf, {10}, b),
                 std::invalid_argument);
    EXPECT_THROW(ColumnSearcher({.side_min_contrast = 6.0}).search(grey, ex, clf, {10}, b),
                 std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::segment
