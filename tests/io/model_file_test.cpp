#include "io/model_file.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "io_test_util.hpp"

namespace monoscan::io {
namespace {
namespace fs = std::filesystem;

// A 20-frame model: 2 x 1280 samples of 6 features (PixelLaser 2.3).
ModelFile twenty_frame_model() {
    ModelFile m;
    m.method = "knn";
    m.features = {"red_mean", "red_var", "green_mean", "green_var", "laws6_var", "laws6_kurt"};
    m.settings = {{"k", "10", 0}, {"threshold", "0.8", 0}, {"patch_px", "20", 0}};
    m.standardization_mean = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
    m.standardization_scale = {1, 2, 3, 4, 5, 6};
    m.training_dataset = "lab-train";
    m.training_frames = "0:20";
    m.training_frame_count = 20;
    std::mt19937 rng(7);
    std::normal_distribution<float> g(0.f, 100.f);
    m.traversable.resize(1280 * 6);
    m.obstacle.resize(1280 * 6);
    for (auto& v : m.traversable) v = g(rng);
    for (auto& v : m.obstacle) v = g(rng);
    return m;
}

void spit(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

TEST(Base64Floats, RoundTripsEveryLength) {
    for (std::size_t n = 0; n < 7; ++n) {
        std::vector<float> v;
        for (std::size_t i = 0; i < n; ++i) v.push_back(static_cast<float>(i) * -1.25f + 3e-7f);
        EXPECT_EQ(decode_floats_base64(encode_floats_base64(v)), v);
    }
    // RFC 4648 example: 1.0f little-endian is 00 00 80 3F.
    EXPECT_EQ(encode_floats_base64({1.0f}), "AACAPw==");
    EXPECT_THROW(decode_floats_base64("AAC*Pw=="), std::invalid_argument);
    EXPECT_THROW(decode_floats_base64("AAA="), std::invalid_argument);  // 2 bytes: not a float
}

TEST(ModelFile, RoundTripIsExactSmallAndFast) {
    const fs::path dir = testing::scratch_dir();
    const ModelFile m = twenty_frame_model();
    write_model_file(dir / "model.yaml", m);
    EXPECT_LE(fs::file_size(dir / "model.yaml"), 2u * 1024 * 1024);
    const auto t0 = std::chrono::steady_clock::now();
    const ModelFile r = read_model_file(dir / "model.yaml");
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LE(ms, 200.0);  // the 50 ms goal is checked in Release by bench/e2e_bench
    EXPECT_EQ(r.method, m.method);
    EXPECT_EQ(r.features, m.features);
    ASSERT_EQ(r.settings.size(), m.settings.size());
    for (std::size_t i = 0; i < r.settings.size(); ++i) {
        EXPECT_EQ(r.settings[i].key, m.settings[i].key);
        EXPECT_EQ(r.settings[i].value, m.settings[i].value);
        EXPECT_GT(r.settings[i].line, 0);
    }
    EXPECT_EQ(r.standardization_mean, m.standardization_mean);
    EXPECT_EQ(r.standardization_scale, m.standardization_scale);
    EXPECT_EQ(r.training_dataset, "lab-train");
    EXPECT_EQ(r.training_frames, "0:20");
    EXPECT_EQ(r.training_frame_count, 20);
    EXPECT_EQ(r.traversable, m.traversable);  // bit-exact floats
    EXPECT_EQ(r.obstacle, m.obstacle);
    ASSERT_NE(r.find_setting("threshold"), nullptr);
    EXPECT_EQ(r.find_setting("threshold")->value, "0.8");
    EXPECT_EQ(r.find_setting("nope"), nullptr);
}

// Bad files fail with one line that names the file (and line).
class BadModelFile : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = testing::scratch_dir();
        ModelFile m = twenty_frame_model();
        m.traversable.resize(4 * 6);
        m.obstacle.resize(3 * 6);
        write_model_file(dir_ / "good.yaml", m);
        good_ = testing::read_text(dir_ / "good.yaml");
    }
    std::string error_for(const std::string& text) {
        spit(dir_ / "bad.yaml", text);
        try {
            read_model_file(dir_ / "bad.yaml");
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos) << e.what();
            EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
            return e.what();
        }
        ADD_FAILURE() << "no error for:\n" << text;
        return {};
    }
    fs::path dir_;
    std::string good_;
};

TEST_F(BadModelFile, GoodOneLoads) { EXPECT_NO_THROW(read_model_file(dir_ / "good.yaml")); }

TEST_F(BadModelFile, MissingFile) { EXPECT_THROW(read_model_file(dir_ / "absent.yaml"), Error); }

TEST_F(BadModelFile, WrongVersion) {
    const auto msg = error_for(testing::replace_once(good_, "version: 2", "version: 3"));
    EXPECT_NE(msg.find("version 3"), std::string::npos) << msg;
    EXPECT_NE(msg.find("bad.yaml:2:"), std::string::npos) << msg;
}

TEST_F(BadModelFile, WrongFormat) {
    EXPECT_NE(error_for(testing::replace_once(good_, "monoscan-model", "other")).find("format"),
              std::string::npos);
}

TEST_F(BadModelFile, UnknownKey) {
    const auto msg = error_for(good_ + "colour: blue\n");
    EXPECT_NE(msg.find("unknown key 'colour'"), std::string::npos) << msg;
}

// Keys that are maps or lists (YAML's `? ` keys), at the top and among the settings: one line at
// the key. The first libFuzzer input of this kind (fuzz/corpus/model_file/crash-complex-key.yaml)
// let yaml-cpp's TypedBadConversion out of the reader.
TEST_F(BadModelFile, KeysThatAreNotNames) {
    auto msg = error_for(good_ + "? [colour, blue]\n: 1\n");
    EXPECT_NE(msg.find("a key in the model file is not a plain name"), std::string::npos) << msg;
    const std::string at = "settings:\n";
    ASSERT_NE(good_.find(at), std::string::npos);
    msg = error_for(testing::replace_once(good_, at, at + "  ? {a: 1}\n  : 2\n"));
    EXPECT_NE(msg.find("a key in settings is not a plain name"), std::string::npos) << msg;
    const fs::path found =
        fs::path(MONOSCAN_TEST_DATA) / "../../fuzz/corpus/model_file/crash-complex-key.yaml";
    try {
        read_model_file(found);
        ADD_FAILURE() << "accepted " << found;
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("not a plain name"), std::string::npos) << e.what();
    }
}

TEST_F(BadModelFile, FeatureSetDoesNotMatchData) {
    // One feature name fewer: standardisation and samples no longer match.
    const auto msg = error_for(testing::replace_once(good_, "red_mean, ", ""));
    EXPECT_NE(msg.find("features"), std::string::npos) << msg;
}

TEST_F(BadModelFile, SampleCountDoesNotMatchBlob) {
    const auto msg = error_for(testing::replace_once(good_, "count: 4", "count: 5"));
    EXPECT_NE(msg.find("expected 5 x 6"), std::string::npos) << msg;
}

TEST_F(BadModelFile, BlobsSpelledOtherwiseReadTheSame) {
    // The reader cuts plain base64 blobs out before parsing (speed); a blob quoted, or on a
    // line with a comment, goes through the YAML parser and must give the same samples.
    std::string quoted, commented;
    std::istringstream lines(good_);
    for (std::string line; std::getline(lines, line);) {
        const auto at = line.find("data: ");
        quoted += at == std::string::npos
                      ? line
                      : line.substr(0, at + 6) + '"' + line.substr(at + 6) + '"';
        commented += line + (at == std::string::npos ? "" : "  # the samples");
        quoted += '\n';
        commented += '\n';
    }
    const ModelFile plain = read_model_file(dir_ / "good.yaml");
    for (const std::string& text : {quoted, commented}) {
        spit(dir_ / "other.yaml", text);
        const ModelFile r = read_model_file(dir_ / "other.yaml");
        EXPECT_EQ(r.traversable, plain.traversable);
        EXPECT_EQ(r.obstacle, plain.obstacle);
    }
    // Errors about a cut blob still name its line.
    std::size_t line = 1;
    for (std::size_t i = 0; i < good_.find("data: "); ++i) line += good_[i] == '\n';
    const auto msg = error_for(testing::replace_once(good_, "count: 4", "count: 5"));
    EXPECT_NE(msg.find("bad.yaml:" + std::to_string(line) + ":"), std::string::npos) << msg;
}

TEST_F(BadModelFile, BrokenYamlAndGarbage) {
    error_for("format: [unclosed\n");
    error_for("just text\n");
    error_for("");
}

TEST(ModelFileWrite, RejectsInconsistentModel) {
    ModelFile m = twenty_frame_model();
    m.standardization_scale.pop_back();
    EXPECT_THROW(write_model_file(testing::scratch_dir() / "m.yaml", m), std::invalid_argument);
    m = twenty_frame_model();
    m.obstacle.pop_back();
    EXPECT_THROW(write_model_file(testing::scratch_dir() / "m.yaml", m), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::io
