#include "io/gp_model.hpp"

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace monoscan::io {
namespace {

namespace fs = std::filesystem;

scan::GpRangeModel small_gp_model() {
    scan::GpRangeModel m;
    m.image_kind = scan::ColumnImageKind::Panorama;
    m.image_width = 160, m.image_height = 120;
    m.features = scan::ColumnFeatureKind::Edges;
    m.edges.laws5_threshold = {1500, 2500};
    Eigen::MatrixXd X = Eigen::MatrixXd::Random(50, 4) * 30.0;
    Eigen::VectorXd y = (X.col(0).array() * 0.05 + 2.0).matrix();
    const classify::InputScaler s = classify::InputScaler::fit(X);
    classify::SparseGp gp;
    gp.fit(X, y, classify::random_rows(X, 10, 1), {0.1, 0.2, -2.0}, s);
    m.gp = gp;
    m.gbp = true;
    m.smoothing.length_rad = 0.07;
    return m;
}

TEST(GpModelFile, RoundTripPredictsTheSame) {
    const fs::path dir = fs::temp_directory_path() / ("gp_model_" + std::to_string(getpid()));
    fs::create_directories(dir);
    const scan::GpRangeModel m = small_gp_model();
    write_gp_model(dir / "m.json", m);
    const scan::GpRangeModel r = read_gp_model(dir / "m.json");
    EXPECT_EQ(r.image_kind, m.image_kind);
    EXPECT_EQ(r.edges.laws5_threshold[1], 2500);
    EXPECT_TRUE(r.gbp);
    EXPECT_DOUBLE_EQ(r.smoothing.length_rad, 0.07);
    const Eigen::MatrixXd q = Eigen::MatrixXd::Random(7, 4) * 30.0;
    const auto a = m.gp->predict(q), b = r.gp->predict(q);
    EXPECT_LT((a.mean - b.mean).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((a.variance - b.variance).cwiseAbs().maxCoeff(), 1e-12);

    std::ofstream(dir / "bad.json") << "{\"format\": \"something-else\"}";
    try {
        read_gp_model(dir / "bad.json");
        FAIL() << "no exception";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("not a GP range model"), std::string::npos);
    }
    fs::remove_all(dir);
}

}  // namespace
}  // namespace monoscan::io
