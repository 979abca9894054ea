// Self-supervised model files: a trained model reads back bit-identical and classifies as
// before; a broken file is one error naming the file and the field.

#include "io/selfsup_model.hpp"

#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../classify/selfsup_synthetic.hpp"
#include "core/error.hpp"
#include "io_test_util.hpp"

namespace monoscan::io::selfsup_model_test {
namespace {

using testing::read_text;
using testing::replace_once;
using testing::scratch_dir;
using testing::write_text;

namespace syn = classify::testing;

SelfSupModel trained_model() {
    SelfSupModel m;
    classify::FusedClassifier c(m.config);
    m.report = c.train(syn::frame(syn::Difference::kTexture), syn::labels());
    EXPECT_TRUE(m.report.status.ok) << m.report.status.reason;
    m.parts = c.parts();
    m.image_width = 96;
    m.image_height = 64;
    m.classifier = pipeline::SelfSupOutput::kTexture;
    m.training_dataset = "synthetic";
    m.training_frame = 3;
    m.labels = "mask";
    return m;
}

std::string error_of(const std::filesystem::path& path) {
    try {
        read_selfsup_model(path);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(SelfSupModelFile, RoundTripIsExactAndClassifiesAsTheTrainedModel) {
    const SelfSupModel m = trained_model();
    const auto path = scratch_dir() / "model.json";
    write_selfsup_model(path, m);
    EXPECT_TRUE(is_selfsup_model_file(path));
    const SelfSupModel r = read_selfsup_model(path);
    EXPECT_EQ(r.classifier, pipeline::SelfSupOutput::kTexture);
    EXPECT_EQ(r.image_width, 96);
    EXPECT_EQ(r.training_dataset, "synthetic");
    EXPECT_EQ(r.training_frame, 3);
    EXPECT_EQ(r.labels, "mask");
    EXPECT_EQ(r.config.texture.c_grid, m.config.texture.c_grid);
    EXPECT_EQ(cv::norm(r.parts.colour_table, m.parts.colour_table, cv::NORM_INF), 0.0);
    EXPECT_EQ(r.parts.texture.support_vectors, m.parts.texture.support_vectors);
    EXPECT_EQ(r.parts.texture.coef, m.parts.texture.coef);
    EXPECT_EQ(r.parts.texture.mean, m.parts.texture.mean);
    EXPECT_EQ(r.parts.texture.rho, m.parts.texture.rho);
    EXPECT_EQ(r.parts.texture.prob_a, m.parts.texture.prob_a);
    EXPECT_EQ(r.parts.compatibility.r, m.parts.compatibility.r);
    EXPECT_EQ(r.parts.compatibility.prior, m.parts.compatibility.prior);
    // The rebuilt classifier gives the same I_p, and libsvm's own prediction through the
    // rebuilt svm_model agrees with the dense evaluation.
    classify::FusedClassifier a(m.config), b(r.config);
    a.restore(m.parts);
    b.restore(r.parts);
    const cv::Mat other = syn::frame(syn::Difference::kTexture, 20, 5);
    cv::Mat pa, pb;
    a.classify(other, pa);
    b.classify(other, pb);
    EXPECT_EQ(cv::norm(pa, pb, cv::NORM_INF), 0.0);
    classify::TextureClassifier t(r.config.texture);
    t.restore(r.parts.texture);
    cv::Mat hsv, hue;
    cv::cvtColor(other, hsv, cv::COLOR_BGR2HSV);
    cv::extractChannel(hsv, hue, 0);
    const cv::Mat dense = t.patch_probabilities(hue);
    const cv::Mat f = features::dct_feature_grid(hue, r.config.texture.stride_px);
    for (int k = 0; k < f.rows; k += 5) {
        features::DctFeatures x{};
        for (int j = 0; j < features::kDctFeatureCount; ++j)
            x[static_cast<std::size_t>(j)] = f.at<float>(k, j);
        EXPECT_NEAR(t.libsvm_probability(x), dense.at<float>(k / dense.cols, k % dense.cols), 1e-4);
    }
}

TEST(SelfSupModelFile, BrokenFilesAreOneErrorNamingTheFileAndField) {
    const auto dir = scratch_dir();
    const auto path = dir / "model.json";
    write_selfsup_model(path, trained_model());
    const std::string good = read_text(path);
    const auto broken = [&](const std::string& name, auto edit) {
        nlohmann::ordered_json j = nlohmann::ordered_json::parse(good);
        edit(j);
        write_text(dir / name, j.dump());
        return error_of(dir / name);
    };
    std::string e = broken("nan.json", [](auto& j) { j["texture"]["svm"]["rho"] = nullptr; });
    EXPECT_NE(e.find("nan.json"), std::string::npos) << e;
    EXPECT_NE(e.find("texture.svm.rho: not a number"), std::string::npos) << e;
    e = broken("sv.json", [](auto& j) { j["texture"]["svm"]["support_vectors"][2][4] = "x"; });
    EXPECT_NE(e.find("texture.svm.support_vectors[2][4]"), std::string::npos) << e;
    e = broken("missing.json", [](auto& j) { j["relaxation"].erase("prior"); });
    EXPECT_NE(e.find("relaxation.prior: missing"), std::string::npos) << e;
    e = broken("version.json", [](auto& j) { j["version"] = 9; });
    EXPECT_NE(e.find("version 9 is not supported"), std::string::npos) << e;
    e = broken("table.json", [](auto& j) { j["colour"]["table"][0][0] = 2.0; });
    EXPECT_NE(e.find("colour.table[0]"), std::string::npos) << e;
    e = broken("coef.json", [](auto& j) { j["texture"]["svm"]["coef"].erase(0); });
    EXPECT_NE(e.find("coef"), std::string::npos) << e;
    e = broken("settings.json", [](auto& j) { j["settings"]["texture"]["stride_px"] = 0; });
    EXPECT_NE(e.find("settings: stride_px"), std::string::npos) << e;
    write_text(dir / "inf.json", replace_once(good, "\"rho\": ", "\"rho\": 1e999, \"x\": "));
    e = error_of(dir / "inf.json");
    EXPECT_NE(e.find("number overflow"), std::string::npos) << e;  // JSON has no infinity
    write_text(dir / "cut.json", good.substr(0, good.size() / 2));
    EXPECT_NE(error_of(dir / "cut.json").find("not JSON"), std::string::npos);
    EXPECT_NE(error_of(dir / "none.json").find("cannot open"), std::string::npos);
    EXPECT_FALSE(is_selfsup_model_file(dir / "none.json"));
    write_text(dir / "gp.json", "{\"format\": \"monoscan-gp-range\"}");
    EXPECT_FALSE(is_selfsup_model_file(dir / "gp.json"));
    EXPECT_NE(error_of(dir / "gp.json").find("format: not monoscan-selfsup-model"),
              std::string::npos);
    for (const std::string& e2 : {error_of(dir / "nan.json"), error_of(dir / "cut.json")})
        EXPECT_EQ(e2.find('\n'), std::string::npos) << e2;
}

}  // namespace
}  // namespace monoscan::io::selfsup_model_test
