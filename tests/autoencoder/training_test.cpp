#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "autoencoder/autoencoder.hpp"
#include "tiny.hpp"

namespace monoscan::autoencoder {
namespace {

using testing::tiny_architecture;
using testing::tiny_frames;
using testing::tiny_training;

TEST(AutoencoderTraining, LowersTheHeldOutLossAndKeepsTheBestEpoch) {
    const std::vector<cv::Mat> frames = tiny_frames(6, 32, 32, 4, 11);
    int calls = 0;
    TrainingConfig config = tiny_training(20);
    // From a random output (the output bias at 0), so there is a lot to lower; from the mean
    // (the default) this tiny network's 40 noisy steps do not beat the start (docs).
    config.output_bias_at_mean = false;
    const TrainResult r =
        train(frames, tiny_architecture(), config, [&calls](const EpochReport&) { ++calls; });
    ASSERT_EQ(r.epochs.size(), 20u);
    EXPECT_EQ(calls, 20);
    EXPECT_EQ(r.test_frames.size(), 1u);  // 22 % of 6, rounded, at least one
    EXPECT_EQ(r.train_frames.size(), 5u);
    double best = HUGE_VAL;
    for (const EpochReport& e : r.epochs) best = std::min(best, e.test_loss);
    EXPECT_EQ(r.epochs[static_cast<std::size_t>(r.best_epoch - 1)].test_loss, best);
    EXPECT_LT(best, 0.5 * r.initial_test_loss) << "initial " << r.initial_test_loss;
    // The network returned is the best epoch's: its held-out error is that epoch's loss.
    const cv::Mat& held_out = frames[static_cast<std::size_t>(r.test_frames[0])];
    const ChannelErrors e = reconstruction_errors(r.network, held_out);
    double weighted = 0.0;
    for (std::size_t c = 0; c < e.rmse.size(); ++c)
        weighted += (c == 3 ? 10.0 : 1.0) * e.rmse[c] * e.rmse[c];
    EXPECT_NEAR(0.5 * weighted / 4.0, best, 1e-4 * best + 1e-7);
}

TEST(AutoencoderTraining, TheSameSeedGivesTheSameWeights) {
    const std::vector<cv::Mat> frames = tiny_frames(4, 16, 32, 4, 5);
    TrainingConfig config = tiny_training(3);
    const TrainResult a = train(frames, tiny_architecture(), config);
    const TrainResult b = train(frames, tiny_architecture(), config);
    EXPECT_EQ(a.network.parameters(), b.network.parameters());
    EXPECT_EQ(a.test_frames, b.test_frames);
    config.seed = 2;
    const TrainResult c = train(frames, tiny_architecture(), config);
    EXPECT_NE(a.network.parameters(), c.network.parameters());
}

TEST(AutoencoderTraining, StopsEarlyWhenTheHeldOutLossNoLongerFalls) {
    const std::vector<cv::Mat> frames = tiny_frames(4, 16, 16, 4, 8);
    TrainingConfig config = tiny_training(200);
    config.patience = 1;
    config.learning_rate = 1e-9;  // nothing moves: the first epoch stays the best
    const TrainResult r = train(frames, tiny_architecture(), config);
    EXPECT_TRUE(r.stopped_early);
    EXPECT_LT(r.epochs.size(), 200u);
    EXPECT_EQ(static_cast<int>(r.epochs.size()), r.best_epoch + 1);
}

TEST(AutoencoderTraining, FiveChannelsWithInfrared) {
    const TrainResult r =
        train(tiny_frames(3, 16, 16, 5, 1), tiny_architecture(5), tiny_training(2));
    EXPECT_EQ(r.network.channels(), 5);
    EXPECT_EQ(reconstruction_errors(r.network, tiny_frames(1, 16, 16, 5, 2)[0]).rmse.size(), 5u);
}

TEST(AutoencoderTraining, RefusesBadFramesAndSettings) {
    const Architecture arch = tiny_architecture();
    const TrainingConfig config = tiny_training(1);
    EXPECT_THROW((void)train(tiny_frames(1, 16, 16, 4, 1), arch, config), std::invalid_argument);
    EXPECT_THROW((void)train(tiny_frames(3, 16, 16, 5, 1), arch, config), std::invalid_argument);
    std::vector<cv::Mat> mixed = tiny_frames(2, 16, 16, 4, 1);
    mixed.push_back(tiny_frames(1, 32, 16, 4, 1)[0]);
    EXPECT_THROW((void)train(mixed, arch, config), std::invalid_argument);
    EXPECT_THROW((void)train(tiny_frames(2, 8, 8, 4, 1), arch, config), std::invalid_argument);
    TrainingConfig bad = config;
    bad.crop_px = 24;  // not a multiple of 16
    EXPECT_THROW((void)train(tiny_frames(2, 32, 32, 4, 1), arch, bad), std::invalid_argument);
    bad = config;
    bad.input_dropout = 1.0;
    try {
        bad.validate();
        FAIL() << "accepted dropout 1";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("input_dropout"), std::string::npos);
    }
    bad = config;
    bad.test_fraction = 0.0;
    EXPECT_THROW(bad.validate(), std::invalid_argument);
}

// The sanity check of learning: a two-layer network (one pooling) on one frame, held out as
// itself, must get well below the best constant output (each channel at its mean).
TEST(AutoencoderTraining, ATwoLayerNetworkOverfitsOneFrame) {
    const cv::Mat frame = tiny_frames(1, 32, 32, 4, 21)[0];
    Architecture arch;
    arch.convs_per_stack = {1, 1};
    arch.filters = {8, 8};
    TrainingConfig config = tiny_training(150);
    config.input_dropout = 0.0;
    config.crop_px = 0;  // whole frames: one step per epoch
    const TrainResult r = train({frame, frame}, arch, config);
    const ChannelErrors e = reconstruction_errors(r.network, frame);
    double net = 0.0, constant = 0.0;
    for (std::size_t c = 0; c < 4; ++c) {
        const double w = c == 3 ? config.depth_weight : 1.0;
        net += w * e.rmse[c] * e.rmse[c];
        constant += w * e.stddev[c] * e.stddev[c];
    }
    EXPECT_LT(net, 0.5 * constant) << "weighted MSE " << net << ", constant " << constant;
    EXPECT_LT(e.rmse[3], 0.5 * e.stddev[3]);  // depth, weighted 10x, learned best
}

// AdaDelta's first step: E[g^2] = (1 - rho) g^2, so |dx| = sqrt(eps / ((1 - rho) g^2 + eps)) |g|,
// about sqrt(eps / (1 - rho)) (4.5e-3 for caffe's 0.95 and 1e-6) once g^2 >> eps, and about |g|
// when g^2 << eps.
TEST(AutoencoderTraining, RecordsTheFirstStepsPerLayer) {
    const std::vector<cv::Mat> frames = tiny_frames(3, 16, 16, 4, 4);
    TrainingConfig config = tiny_training(2);
    const TrainResult r = train(frames, tiny_architecture(), config);
    ASSERT_EQ(r.first_steps.size(), static_cast<std::size_t>(kDiagnosticSteps * 4));
    const double full = std::sqrt(config.adadelta_eps / (1.0 - config.adadelta_rho));
    for (const StepStats& s : r.first_steps) {
        EXPECT_GT(s.weight_rms, 0.0);
        EXPECT_GT(s.grad_rms, 0.0);
        EXPECT_GT(s.update_rms, 0.0);
        if (s.step == 1) {
            EXPECT_LE(s.update_rms, full * 1.001);
            EXPECT_GT(s.update_rms, 0.2 * full) << "stack " << s.stack << " conv " << s.conv;
        }
    }
    EXPECT_EQ(r.first_steps.front().step, 1);
    EXPECT_EQ(r.first_steps.back().step, kDiagnosticSteps);
}

TEST(AutoencoderTraining, ChannelErrorsAreRmseAndCaffesHalfSumOfSquares) {
    const ConvAutoencoder net(tiny_architecture(), 3);
    const cv::Mat x = tiny_frames(1, 16, 32, 4, 3)[0];
    const ChannelErrors e = reconstruction_errors(net, x);
    const cv::Mat y = net.reconstruct(x);
    ASSERT_EQ(e.rmse.size(), 4u);
    for (int c = 0; c < 4; ++c) {
        double sse = 0.0;
        for (int r = 0; r < y.rows; ++r)
            for (int k = 0; k < y.cols; ++k) {
                const double d = y.ptr<float>(r)[k * 4 + c] - x.ptr<float>(r)[k * 4 + c];
                sse += d * d;
            }
        EXPECT_NEAR(e.half_sse[static_cast<std::size_t>(c)], 0.5 * sse, 1e-6 * sse + 1e-9);
        EXPECT_NEAR(e.rmse[static_cast<std::size_t>(c)], std::sqrt(sse / (16.0 * 32.0)), 1e-6);
    }
}

}  // namespace
}  // namespace monoscan::autoencoder
