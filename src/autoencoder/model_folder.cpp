// model.yaml and the torch weights archive of a model folder (model_folder.hpp).

#include "autoencoder/model_folder.hpp"

#include <cstddef>
#include <exception>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <ATen/core/Tensor.h>
#include <c10/core/GradMode.h>
#include <c10/util/Exception.h>
#include <torch/serialize/input-archive.h>
#include <torch/serialize/output-archive.h>
#include <yaml-cpp/yaml.h>

#include "autoencoder/network_impl.hpp"
#include "core/error.hpp"

namespace monoscan::autoencoder {
namespace fs = std::filesystem;

namespace {

const char* const kChannelNames[] = {"blue", "green", "red", "depth", "infrared"};

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

/// The archive key of one tensor: "s<stack>.c<conv>.<weight|bias|decoder_bias>".
std::string key(std::size_t stack, std::size_t conv, const char* what) {
    return "s" + std::to_string(stack) + ".c" + std::to_string(conv) + "." + what;
}

template <typename T>
T get(const YAML::Node& parent, const char* name, const std::string& file) {
    const YAML::Node node = parent[name];
    if (!node) {
        throw Error(file, parent.Mark().line + 1, std::string("missing key '") + name + "'");
    }
    try {
        return node.as<T>();
    } catch (const YAML::Exception&) {
        throw Error(file, node.Mark().line + 1, std::string("bad value of '") + name + "'");
    }
}

}  // namespace

std::string model_yaml(const ModelInfo& info) {
    const Architecture& a = info.architecture;
    const TrainingConfig& t = info.training;
    YAML::Emitter out;
    out.SetDoublePrecision(8);
    out << YAML::BeginMap;
    out << YAML::Key << "method" << YAML::Value << "autoencoder";
    out << YAML::Key << "format" << YAML::Value << 1;
    out << YAML::Key << "channels" << YAML::Value << a.channels;
    out << YAML::Key << "channel_names" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (int c = 0; c < a.channels; ++c) out << kChannelNames[c];
    out << YAML::EndSeq;
    out << YAML::Key << "max_depth_mm" << YAML::Value << info.max_depth_mm;
    out << YAML::Key << "architecture" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "convs_per_stack" << YAML::Value << YAML::Flow << a.convs_per_stack;
    out << YAML::Key << "filters" << YAML::Value << YAML::Flow << a.filters;
    out << YAML::Key << "pool_last_stack" << YAML::Value << a.pool_last_stack;
    out << YAML::Key << "cell_px" << YAML::Value << a.cell_px();
    out << YAML::Key << "feature_dim" << YAML::Value << a.feature_dim();
    out << YAML::EndMap;
    out << YAML::Key << "training" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "dataset" << YAML::Value << info.dataset;
    out << YAML::Key << "frames" << YAML::Value << info.frames;
    out << YAML::Key << "train_frames" << YAML::Value << info.train_frames;
    out << YAML::Key << "test_frames" << YAML::Value << info.test_frames;
    out << YAML::Key << "max_epochs" << YAML::Value << t.max_epochs;
    out << YAML::Key << "patience" << YAML::Value << t.patience;
    out << YAML::Key << "test_fraction" << YAML::Value << t.test_fraction;
    out << YAML::Key << "crop_px" << YAML::Value << t.crop_px;
    out << YAML::Key << "crops_per_frame" << YAML::Value << t.crops_per_frame;
    out << YAML::Key << "batch_size" << YAML::Value << t.batch_size;
    out << YAML::Key << "input_dropout" << YAML::Value << t.input_dropout;
    out << YAML::Key << "depth_weight" << YAML::Value << t.depth_weight;
    out << YAML::Key << "solver" << YAML::Value << "adadelta";
    out << YAML::Key << "adadelta_rho" << YAML::Value << t.adadelta_rho;
    out << YAML::Key << "adadelta_eps" << YAML::Value << t.adadelta_eps;
    out << YAML::Key << "learning_rate" << YAML::Value << t.learning_rate;
    out << YAML::Key << "loss_scale" << YAML::Value
        << (t.per_image_loss ? "per_image" : "per_value");
    out << YAML::Key << "output_bias_at_mean" << YAML::Value << t.output_bias_at_mean;
    out << YAML::Key << "seed" << YAML::Value << t.seed;
    out << YAML::Key << "threads" << YAML::Value << t.threads;
    out << YAML::Key << "epochs_run" << YAML::Value << info.epochs_run;
    out << YAML::Key << "best_epoch" << YAML::Value << info.best_epoch;
    out << YAML::Key << "best_test_loss" << YAML::Value << info.best_test_loss;
    out << YAML::Key << "seconds" << YAML::Value << info.seconds;
    out << YAML::EndMap;
    out << YAML::Key << "weights" << YAML::Value << kWeightsFileName;
    out << YAML::EndMap;
    return std::string(out.c_str()) + "\n";
}

ModelInfo read_model_yaml(const fs::path& file) {
    const std::string name = file.string();
    if (!fs::is_regular_file(file)) throw Error(name, 0, "no such model file");
    YAML::Node root;
    try {
        root = YAML::LoadFile(name);
    } catch (const YAML::Exception& e) {
        throw Error(name, e.mark.line + 1, "not YAML: " + e.msg);
    }
    if (!root.IsMap()) throw Error(name, 0, "not a model file (no YAML map)");
    const auto method = get<std::string>(root, "method", name);
    if (method != "autoencoder") {
        throw Error(name, root["method"].Mark().line + 1,
                    "method is '" + method + "', not autoencoder");
    }
    ModelInfo info;
    Architecture& a = info.architecture;
    a.channels = get<int>(root, "channels", name);
    info.max_depth_mm = get<int>(root, "max_depth_mm", name);
    const YAML::Node arch = root["architecture"];
    if (!arch || !arch.IsMap()) throw Error(name, 0, "missing map 'architecture'");
    a.convs_per_stack = get<std::vector<int>>(arch, "convs_per_stack", name);
    a.filters = get<std::vector<int>>(arch, "filters", name);
    a.pool_last_stack = get<bool>(arch, "pool_last_stack", name);
    try {
        a.validate();
    } catch (const std::invalid_argument& e) {
        throw Error(name, arch.Mark().line + 1, e.what());
    }
    if (const YAML::Node t = root["training"]; t && t.IsMap()) {
        // Only a record: a model that lacks some of it still encodes.
        info.dataset = t["dataset"].as<std::string>("");
        info.frames = t["frames"].as<std::string>("");
        info.best_epoch = t["best_epoch"].as<int>(0);
        info.epochs_run = t["epochs_run"].as<int>(0);
        info.best_test_loss = t["best_test_loss"].as<double>(0.0);
        info.seconds = t["seconds"].as<double>(0.0);
        info.training.seed = t["seed"].as<std::uint64_t>(info.training.seed);
    }
    return info;
}

void save_weights(const ConvAutoencoder& network, const fs::path& file) {
    torch::serialize::OutputArchive archive;
    const auto& stacks = network.impl().stacks;
    for (std::size_t s = 0; s < stacks.size(); ++s) {
        for (std::size_t k = 0; k < stacks[s].size(); ++k) {
            archive.write(key(s, k, "weight"), stacks[s][k].weight.detach());
            archive.write(key(s, k, "bias"), stacks[s][k].bias.detach());
            archive.write(key(s, k, "decoder_bias"), stacks[s][k].decoder_bias.detach());
        }
    }
    try {
        archive.save_to(file.string());
    } catch (const c10::Error& e) {
        throw Error(file.string(), 0, "cannot write: " + first_line(e.what_without_backtrace()));
    }
}

ConvAutoencoder load_network(const fs::path& model_dir) {
    // A folder, or its model.yaml named directly.
    const bool is_yaml = !fs::is_directory(model_dir) && model_dir.extension() == ".yaml";
    const fs::path yaml = is_yaml ? model_dir : model_dir / kModelFileName;
    const ModelInfo info = read_model_yaml(yaml);
    const fs::path weights = yaml.parent_path() / kWeightsFileName;
    const std::string name = weights.string();
    if (!fs::is_regular_file(weights)) throw Error(name, 0, "no such weights file");
    torch::serialize::InputArchive archive;
    try {
        archive.load_from(name);
    } catch (const c10::Error& e) {
        throw Error(name, 0, "not a torch weights file: " + first_line(e.what_without_backtrace()));
    }
    ConvAutoencoder network(info.architecture, 0);
    const c10::NoGradGuard no_grad;
    auto& stacks = network.impl().stacks;
    for (std::size_t s = 0; s < stacks.size(); ++s) {
        for (std::size_t k = 0; k < stacks[s].size(); ++k) {
            auto& layer = stacks[s][k];
            for (auto [what, target] :
                 {std::pair<const char*, at::Tensor*>{"weight", &layer.weight},
                  {"bias", &layer.bias},
                  {"decoder_bias", &layer.decoder_bias}}) {
                at::Tensor stored;
                if (!archive.try_read(key(s, k, what), stored)) {
                    throw Error(name, 0,
                                "no tensor " + key(s, k, what) +
                                    " (the architecture in model.yaml differs)");
                }
                if (stored.sizes() != target->sizes() || stored.scalar_type() != at::kFloat) {
                    std::ostringstream msg;
                    msg << "tensor " << key(s, k, what) << " is " << stored.sizes()
                        << ", model.yaml's architecture needs " << target->sizes();
                    throw Error(name, 0, msg.str());
                }
                target->copy_(stored);
            }
        }
    }
    return network;
}

std::unique_ptr<cluster::FeatureEncoder> load_encoder(const fs::path& model_dir) {
    return std::make_unique<ConvAutoencoder>(load_network(model_dir));
}

}  // namespace monoscan::autoencoder
