#include "io/map_picture.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

namespace monoscan::io {
namespace {

// A 20 m x 20 m grid at 0.1 m: a 2 m x 2 m block of occupied cells in the middle (441 cells,
// so 0.5 % of them is 2), a free ray far out, and one stray hit in a corner.
mapping::OccupancyGrid room() {
    mapping::OccupancyGrid g(mapping::GridGeometry(0.1, Eigen::Vector2d(-10, -10), 200, 200), 0.0f);
    for (int y = 90; y <= 110; ++y)
        for (int x = 90; x <= 110; ++x) g.at({x, y}) = 2.0f;
    for (int x = 110; x < 200; ++x) g.at({x, 100}) = -2.0f;  // a long free ray
    g.at({2, 2}) = 2.0f;                                     // a stray hit
    return g;
}

TEST(MapPicture, CropsToTheWallsPlusTheMarginNotToEveryKnownCell) {
    const MapPicture pic = map_picture(room(), 1.0);
    // The walls span cells 90..110 (21 cells), the margin adds 10 on each side.
    EXPECT_EQ(pic.view.width(), 41);
    EXPECT_EQ(pic.view.height(), 41);
    EXPECT_NEAR(pic.view.origin().x(), -10 + 0.1 * 80, 1e-9);
    EXPECT_EQ(pic.scale, 8);  // 1000 px / 41 cells, at most 8
    EXPECT_EQ(pic.image.cols, 41 * 8);
}

TEST(MapPicture, IncludedPointsWidenTheWindow) {
    const MapPicture pic = map_picture(room(), 0.0, {Eigen::Vector2d(5.0, 0.0)});
    EXPECT_EQ(pic.view.width(), 150 - 90 + 1);  // to the cell of x = 5 m
    EXPECT_EQ(pic.view.height(), 21);
}

TEST(MapPicture, AnEmptyGridShowsItAll) {
    const mapping::OccupancyGrid g(mapping::GridGeometry(0.5, Eigen::Vector2d(0, 0), 4, 3), 0.0f);
    const MapPicture pic = map_picture(g, 0.0);
    EXPECT_EQ(pic.view.width(), 4);
    EXPECT_EQ(pic.view.height(), 3);
}

TEST(FinishMapPicture, TheBandCoversNoMapPixel) {
    const MapPicture pic = map_picture(room(), 1.0);
    auto legend = map_legend_cells();
    legend.push_back({cv::Scalar(0, 0, 255), "a long legend entry that wraps to a new row"});
    const cv::Mat out = finish_map_picture(pic, legend);
    ASSERT_GT(out.rows, pic.image.rows + 40);
    // The map inside its frame line is unchanged.
    const cv::Rect inner(1, 1, pic.image.cols - 2, pic.image.rows - 2);
    EXPECT_EQ(cv::norm(out(inner), pic.image(inner), cv::NORM_INF), 0.0);
    // Something is drawn in the band (the scale bar is black).
    cv::Mat band = out(cv::Rect(0, pic.image.rows, out.cols, out.rows - pic.image.rows));
    cv::Mat black;
    cv::inRange(band, cv::Scalar(0, 0, 0), cv::Scalar(0, 0, 0), black);
    EXPECT_GT(cv::countNonZero(black), 50);
}

}  // namespace
}  // namespace monoscan::io
