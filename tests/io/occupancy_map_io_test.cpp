#include "io/occupancy_map_io.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "core/error.hpp"
#include "io_test_util.hpp"

namespace monoscan::io {
namespace {
namespace fs = std::filesystem;

mapping::OccupancyGrid tiny_grid() {
    mapping::OccupancyGrid g(mapping::GridGeometry(0.1, Eigen::Vector2d(-0.5, 1.0), 5, 3), 0.0f);
    g.at({0, 0}) = 3.0f;   // occupied
    g.at({1, 0}) = -3.0f;  // free
    g.at({4, 2}) = 3.0f;   // occupied, top right
    g.at({2, 1}) = -0.1f;  // observed but undecided (p = 0.475): unknown
    return g;
}

TEST(OccupancyMapIo, RoundTripThroughMapServerKeepsStatesAndGeometry) {
    const fs::path dir = testing::scratch_dir();
    const mapping::MappingConfig config;
    const mapping::OccupancyGrid grid = tiny_grid();
    write_occupancy_map(dir / "m", grid, config);
    EXPECT_TRUE(fs::exists(dir / "m.yaml"));
    EXPECT_TRUE(fs::exists(dir / "m.pgm"));
    const cv::Mat png = cv::imread((dir / "m.png").string());
    ASSERT_FALSE(png.empty());
    // A picture (io/map_picture): the 5 x 3 cells plus 1 m (10 cells) on each side at 8 px
    // per cell, north up, then the band with the scale bar and the legend.
    EXPECT_EQ(png.cols, 320);
    EXPECT_GT(png.rows, 23 * 8);
    EXPECT_LT(png.at<cv::Vec3b>((22 - 12) * 8 + 4, 14 * 8 + 4)[0], 50);   // occupied (4, 2)
    EXPECT_GT(png.at<cv::Vec3b>((22 - 10) * 8 + 4, 11 * 8 + 4)[0], 240);  // free (1, 0)
    EXPECT_EQ(png.at<cv::Vec3b>(4, 4)[0], 205);                           // the margin: unknown

    const LoadedMap loaded = read_occupancy_map(dir / "m.yaml");
    EXPECT_EQ(loaded.grid.geometry().width(), 5);
    EXPECT_EQ(loaded.grid.geometry().height(), 3);
    EXPECT_NEAR(loaded.grid.geometry().origin().x(), -0.5, 1e-9);
    EXPECT_NEAR(loaded.grid.geometry().origin().y(), 1.0, 1e-9);
    EXPECT_NEAR(loaded.config.resolution_m, 0.1, 1e-12);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 5; ++x)
            EXPECT_EQ(mapping::cell_state(loaded.grid.at({x, y}), loaded.config),
                      mapping::cell_state(grid.at({x, y}), config))
                << x << "," << y;
}

TEST(OccupancyMapIo, ConversionTable) {
    const MapServerMap m = to_map_server(tiny_grid(), mapping::MappingConfig{});
    EXPECT_EQ(m.at(0, 0), 95);  // p = 0.953
    EXPECT_EQ(m.at(0, 1), 5);
    EXPECT_EQ(m.at(0, 2), -1);  // never observed
    EXPECT_EQ(m.at(1, 2), 48);
    const mapping::OccupancyGrid back = from_map_server(m, "test");
    EXPECT_EQ(back.at({0, 2}), 0.0f);
    EXPECT_GT(back.at({0, 0}), 2.0f);
}

TEST(OccupancyMapIo, BadMapsAreErrorsNamingTheFile) {
    MapServerMap m = to_map_server(tiny_grid(), mapping::MappingConfig{});
    m.origin_yaw = 0.3;
    EXPECT_THROW(from_map_server(m, "rotated.yaml"), Error);
    m.origin_yaw = 0.0;
    m.cells.pop_back();
    EXPECT_THROW(from_map_server(m, "short.yaml"), Error);
    const fs::path dir = testing::scratch_dir();
    EXPECT_THROW(write_occupancy_map(dir / "empty", mapping::OccupancyGrid(), {}), Error);
    // YAML and PGM disagree: the image named in the YAML is missing.
    write_occupancy_map(dir / "m", tiny_grid(), {});
    fs::remove(dir / "m.pgm");
    try {
        read_occupancy_map(dir / "m.yaml");
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("m."), std::string::npos);
    }
}

}  // namespace
}  // namespace monoscan::io
