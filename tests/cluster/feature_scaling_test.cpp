#include "cluster/feature_scaling.hpp"

#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "cluster/cell_stats_encoder.hpp"
#include "cluster/feature_map.hpp"

namespace monoscan::cluster {
namespace {

// Three dimensions: a wide one (spread 100), a narrow one (spread 0.01) and a constant.
std::vector<FeatureMap> sample_maps() {
    cv::RNG rng(3);
    std::vector<FeatureMap> maps;
    for (int m = 0; m < 3; ++m) {
        FeatureMap map(4, 5, 3, 8);
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 5; ++c) {
                auto v = map.at(r, c);
                v[0] = static_cast<float>(500.0 + rng.gaussian(100.0));
                v[1] = static_cast<float>(0.2 + rng.gaussian(0.01));
                v[2] = 7.0F;
            }
        maps.push_back(map);
    }
    return maps;
}

TEST(FeatureScaling, GivesEveryVaryingDimensionMeanZeroAndUnitSpread) {
    std::vector<FeatureMap> maps = sample_maps();
    const FeatureScaling s = FeatureScaling::fit(maps);
    EXPECT_NEAR(s.mean[0], 500.0, 30.0);
    EXPECT_NEAR(s.mean[2], 7.0, 1e-5);
    EXPECT_FLOAT_EQ(s.inv_std[2], 1.0F);  // a constant is left unscaled
    double sum[3] = {0, 0, 0}, sq[3] = {0, 0, 0};
    int n = 0;
    for (FeatureMap& map : maps) {
        s.apply(map);
        for (std::size_t i = 0; i < map.values.size(); ++i) {
            sum[i % 3] += map.values[i];
            sq[i % 3] += map.values[i] * map.values[i];
        }
        n += static_cast<int>(map.cells());
    }
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(sum[d] / n, 0.0, 1e-4) << d;
    EXPECT_NEAR(std::sqrt(sq[0] / n), 1.0, 1e-3);
    EXPECT_NEAR(std::sqrt(sq[1] / n), 1.0, 1e-3);
    EXPECT_NEAR(sq[2], 0.0, 1e-6);
}

TEST(FeatureScaling, TheEncoderWrapsAnotherAndRefusesMismatches) {
    const cv::Mat prepared(16, 24, CV_32FC4, cv::Scalar(0.1, 0.2, 0.3, 0.4));
    cv::Mat varied = prepared.clone();
    varied(cv::Rect(8, 0, 8, 16)).setTo(cv::Scalar(0.9, 0.8, 0.7, 0.6));
    CellStatsEncoder cells(4, 8);
    const FeatureScaling s = FeatureScaling::fit({cells.encode(varied)});
    StandardisedEncoder wrapped(std::make_unique<CellStatsEncoder>(4, 8), s);
    EXPECT_EQ(wrapped.dim(), cells.dim());
    EXPECT_EQ(wrapped.channels(), 4);
    FeatureMap expected = cells.encode(varied);
    s.apply(expected);
    EXPECT_EQ(wrapped.encode(varied).values, expected.values);
    EXPECT_NE(expected.values, cells.encode(varied).values);

    FeatureMap other(2, 2, 3, 8);
    EXPECT_THROW(s.apply(other), std::invalid_argument);
    EXPECT_THROW((void)FeatureScaling::fit({}), std::invalid_argument);
    EXPECT_THROW((void)FeatureScaling::fit({cells.encode(varied), other}), std::invalid_argument);
    EXPECT_THROW(StandardisedEncoder(std::make_unique<CellStatsEncoder>(5, 8), s),
                 std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::cluster
