#include "scan/gp_range.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

namespace monoscan::scan {
namespace {

constexpr int kW = 64, kH = 96;

double true_range(double row) { return 100.0 / (row - 10.0) + 0.2; }

// A perspective frame: an obstacle (textured, bright) above a dark floor whose boundary row
// wanders smoothly across the columns; truth rows and ranges per column.
struct Synthetic {
    cv::Mat bgr;
    std::vector<float> rows, ranges;
};
Synthetic make_frame(std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double a = 35 + 30 * u(rng), b = 8 * u(rng), ph = 6.28 * u(rng);
    Synthetic s;
    s.bgr = cv::Mat(kH, kW, CV_8UC3);
    for (int c = 0; c < kW; ++c) {
        const int edge = static_cast<int>(std::lround(a + b * std::sin(ph + 0.1 * c)));
        s.rows.push_back(static_cast<float>(edge));
        s.ranges.push_back(static_cast<float>(true_range(edge + 0.5)));
        for (int r = 0; r < kH; ++r) {
            const int v =
                r >= edge ? 50 + static_cast<int>(rng() % 5) : 170 + static_cast<int>(rng() % 20);
            s.bgr.at<cv::Vec3b>(r, c) =
                cv::Vec3b(static_cast<std::uint8_t>(v), static_cast<std::uint8_t>(v),
                          static_cast<std::uint8_t>(v));
        }
    }
    return s;
}

BeamColumns all_columns() {
    BeamColumns b{-0.5, 1.0 / kW, {}};
    for (int c = 0; c < kW; ++c) b.columns.push_back(c);
    return b;
}

GpRangeModel train(ColumnFeatureKind kind, int frames) {
    GpRangeModel m;
    m.image_kind = ColumnImageKind::Perspective;
    m.image_width = kW, m.image_height = kH;
    m.features = kind;
    m.edges.lmd.lightmap_sigma_px = 5.0;
    std::vector<ColumnImage> images;
    std::vector<std::vector<float>> rows;
    TrainingSet set;
    std::vector<Synthetic> data;
    for (int i = 0; i < frames; ++i)
        data.push_back(make_frame(100 + static_cast<std::uint64_t>(i)));
    for (const auto& s : data) {
        images.push_back(make_column_image(s.bgr, std::nullopt, m.edges.lmd));
        rows.push_back(s.rows);
    }
    m.edges = optimise_edge_params(images, rows, m.edges).params;
    m.pca_row_step = 2;
    if (kind == ColumnFeatureKind::Pca) m.pca = fit_column_pca(images, m.pca_row_step, 6, 16);
    for (std::size_t i = 0; i < data.size(); ++i)
        add_training_frame(set, m, images[i], all_columns().columns, data[i].ranges, 5.0);
    GpRangeConfig cfg;
    cfg.features = kind;
    cfg.inducing = 32;
    cfg.hyper_subset = 120;
    fit_range_function(m, set, cfg);
    return m;
}

double test_rmse(const GpRangeModel& m) {
    RangeErrorStats st;
    for (int i = 0; i < 5; ++i) {
        const Synthetic s = make_frame(900 + static_cast<std::uint64_t>(i));
        const ColumnImage im = make_column_image(s.bgr, std::nullopt, m.edges.lmd);
        const RangeScan scan = predict_scan(m, im, all_columns(), kW, kH);
        EXPECT_NO_THROW(scan.validate());
        for (float sigma : scan.sigmas) EXPECT_TRUE(std::isfinite(sigma) && sigma >= 0.0f);
        st.add(scan, s.ranges, 5.0);
    }
    return st.rmse();
}

TEST(GpRange, EdgeThresholdsAreTunedToTheLaserRows) {
    std::vector<ColumnImage> images;
    std::vector<std::vector<float>> rows;
    EdgeParams p;
    p.lmd.lightmap_sigma_px = 5.0;
    for (int i = 0; i < 3; ++i) {
        const Synthetic s = make_frame(static_cast<std::uint64_t>(i));
        images.push_back(make_column_image(s.bgr, std::nullopt, p.lmd));
        rows.push_back(s.rows);
    }
    const EdgeSearchResult r = optimise_edge_params(images, rows, p);
    for (double e : r.mean_error_px) EXPECT_LT(e, 2.5);
    std::vector<std::vector<float>> none(3, std::vector<float>(kW, std::nanf("")));
    EXPECT_THROW(optimise_edge_params(images, none, p), std::invalid_argument);
}

TEST(GpRange, ParametricAndGaussianProcessRecoverTheRangeFunction) {
    const GpRangeModel c1 = train(ColumnFeatureKind::Laws5, 4);
    EXPECT_LT(test_rmse(c1), 0.25);
    const GpRangeModel c5 = train(ColumnFeatureKind::Edges, 4);
    EXPECT_LT(test_rmse(c5), 0.25);
    const GpRangeModel c7 = train(ColumnFeatureKind::Pca, 4);
    EXPECT_LT(test_rmse(c7), 0.6);
}

TEST(GpRange, ModelRefusesTheOtherImageKindAndSize) {
    const GpRangeModel m = train(ColumnFeatureKind::Edges, 3);
    const Synthetic s = make_frame(5);
    ColumnImage im = make_column_image(s.bgr, std::nullopt, m.edges.lmd);
    EXPECT_THROW(predict_scan(m, im, all_columns(), kW + 1, kH), std::invalid_argument);
    im.kind = ColumnImageKind::Panorama;
    try {
        predict_scan(m, im, all_columns(), kW, kH);
        FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("trained on perspective"), std::string::npos);
    }
}

TEST(GpRange, TrainingWithoutRangesOrWithoutEdgesIsRefused) {
    GpRangeModel m;
    m.image_width = kW, m.image_height = kH;
    const Synthetic s = make_frame(1);
    const ColumnImage im = make_column_image(s.bgr, std::nullopt, m.edges.lmd);
    TrainingSet set;
    add_training_frame(set, m, im, all_columns().columns, std::vector<float>(kW, std::nanf("")),
                       5.0);
    EXPECT_EQ(set.columns_no_range, kW);
    try {
        fit_range_function(m, set, GpRangeConfig{});
        FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("no training column has a laser"), std::string::npos);
    }
    // A featureless frame: every edge feature is "no edge" in every column.
    const cv::Mat flat(kH, kW, CV_8UC3, cv::Scalar(90, 90, 90));
    TrainingSet flat_set;
    add_training_frame(flat_set, m, make_column_image(flat, std::nullopt, m.edges.lmd),
                       all_columns().columns, s.ranges, 5.0);
    EXPECT_THROW(fit_range_function(m, flat_set, GpRangeConfig{}), std::invalid_argument);
}

TEST(GpRange, PanoramaBeamsAreCentredAndUniform) {
    camera::OmniConfig oc;
    oc.columns = 720;
    const camera::OmniUnwarper u(oc);
    const BeamColumns b = panorama_beams(u, 2);
    ASSERT_EQ(b.columns.size(), 360u);
    EXPECT_NEAR(b.angle_min, -std::numbers::pi, 1e-9);
    EXPECT_NEAR(b.angle_increment, std::numbers::pi / 180.0, 1e-12);
    for (std::size_t i = 0; i < b.columns.size(); ++i) {
        const double want = b.angle_min + static_cast<double>(i) * b.angle_increment;
        const double got = u.bearing_of_column(b.columns[i]);
        EXPECT_NEAR(std::remainder(got - want, 2 * std::numbers::pi), 0.0, 1e-9);
    }
}

}  // namespace
}  // namespace monoscan::scan
