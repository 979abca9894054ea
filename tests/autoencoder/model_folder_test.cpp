#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "autoencoder/autoencoder.hpp"
#include "autoencoder/model_folder.hpp"
#include "core/error.hpp"
#include "tiny.hpp"

namespace monoscan::autoencoder {
namespace {
namespace fs = std::filesystem;
using testing::tiny_architecture;
using testing::tiny_frames;
using testing::tiny_training;

class ModelFolder : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("monoscan_autoencoder_" +
                std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    static void write(const fs::path& file, const std::string& text) {
        std::ofstream(file, std::ios::binary) << text;
    }
    /// Writes a model folder as `train --method autoencoder` does (it does so atomically).
    void save(const ConvAutoencoder& net, const ModelInfo& info) const {
        fs::create_directories(dir_);
        write(dir_ / kModelFileName, model_yaml(info));
        save_weights(net, dir_ / kWeightsFileName);
    }
    static std::string error_of(const fs::path& dir) {
        try {
            (void)load_encoder(dir);
        } catch (const Error& e) {
            return e.what();
        }
        return "";
    }
    fs::path dir_;
};

TEST_F(ModelFolder, SaveLoadRoundTripGivesIdenticalFeatures) {
    const TrainResult trained =
        train(tiny_frames(3, 16, 16, 4, 1), tiny_architecture(), tiny_training(2));
    ModelInfo info;
    info.architecture = trained.network.architecture();
    info.dataset = "tiny";
    info.frames = "0:3";
    info.best_epoch = trained.best_epoch;
    save(trained.network, info);

    const std::unique_ptr<cluster::FeatureEncoder> loaded = load_encoder(dir_);
    EXPECT_EQ(loaded->channels(), 4);
    EXPECT_EQ(loaded->dim(), 6);
    EXPECT_EQ(loaded->cell_px(), 8);
    const cv::Mat frame = tiny_frames(1, 24, 40, 4, 9)[0];
    EXPECT_EQ(loaded->encode(frame).values, trained.network.encode(frame).values);
    // model.yaml's path works as well as its folder.
    EXPECT_EQ(load_network(dir_ / kModelFileName).parameters(), trained.network.parameters());

    const ModelInfo back = read_model_yaml(dir_ / kModelFileName);
    EXPECT_EQ(back.architecture.filters, info.architecture.filters);
    EXPECT_EQ(back.architecture.convs_per_stack, info.architecture.convs_per_stack);
    EXPECT_EQ(back.architecture.channels, 4);
    EXPECT_EQ(back.dataset, "tiny");
    EXPECT_EQ(back.best_epoch, trained.best_epoch);
    std::ifstream yaml(dir_ / kModelFileName);
    const std::string text((std::istreambuf_iterator<char>(yaml)),
                           std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("method: autoencoder"), std::string::npos);
    EXPECT_NE(text.find("depth_weight: 10"), std::string::npos);
}

TEST_F(ModelFolder, MissingOrBadFilesAreRefusedNamingTheFile) {
    EXPECT_NE(error_of(dir_).find("model.yaml"), std::string::npos);
    const ConvAutoencoder net(tiny_architecture(), 1);
    ModelInfo info;
    info.architecture = tiny_architecture();
    save(net, info);
    ASSERT_EQ(error_of(dir_), "");

    fs::remove(dir_ / kWeightsFileName);
    const std::string missing = error_of(dir_);
    EXPECT_NE(missing.find("autoencoder.pt"), std::string::npos) << missing;
    EXPECT_NE(missing.find("no such weights file"), std::string::npos) << missing;

    write(dir_ / kWeightsFileName, "not a torch archive\n");
    const std::string garbage = error_of(dir_);
    EXPECT_NE(garbage.find("autoencoder.pt: not a torch weights file"), std::string::npos)
        << garbage;
    EXPECT_EQ(garbage.find('\n'), std::string::npos) << "one line: " << garbage;

    // Weights of another architecture than model.yaml says.
    save(net, info);
    Architecture other = tiny_architecture();
    other.filters = {4, 4, 6, 7};
    info.architecture = other;
    write(dir_ / kModelFileName, model_yaml(info));
    EXPECT_NE(error_of(dir_).find("architecture"), std::string::npos) << error_of(dir_);

    write(dir_ / kModelFileName, "method: knn\n");
    EXPECT_NE(error_of(dir_).find("not autoencoder"), std::string::npos) << error_of(dir_);
    write(dir_ / kModelFileName, "method: autoencoder\nchannels: 3\n");
    EXPECT_NE(error_of(dir_).find("model.yaml"), std::string::npos) << error_of(dir_);
}

}  // namespace
}  // namespace monoscan::autoencoder
