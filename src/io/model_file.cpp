#include "io/model_file.hpp"

#include <yaml-cpp/yaml.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "core/error.hpp"
#include "io/atomic_file.hpp"

namespace monoscan::io {
namespace fs = std::filesystem;

namespace {
constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
constexpr const char* kModelFormat = "monoscan-model";

int line_of(const YAML::Node& node) { return node.Mark().line + 1; }

[[noreturn]] void fail(const fs::path& path, const YAML::Node& node, const std::string& what) {
    throw Error(path.string(), node.IsDefined() ? line_of(node) : 0, what);
}

// A key that is itself a map, a list or empty (YAML's `? ` keys) names nothing; yaml-cpp's
// as<std::string> on it threw its own TypedBadConversion out of the reader (a libFuzzer finding,
// fuzz/corpus/model_file/crash-complex-key.yaml).
std::string key_name(const fs::path& path, const YAML::Node& key, const std::string& where) {
    if (!key.IsScalar()) fail(path, key, "a key in " + where + " is not a plain name");
    return key.Scalar();
}

void check_keys(const fs::path& path, const YAML::Node& map, const std::set<std::string>& known,
                const std::string& where) {
    if (!map.IsMap()) fail(path, map, where + " must be a map");
    for (const auto& kv : map) {
        const std::string key = key_name(path, kv.first, where);
        if (!known.count(key)) fail(path, kv.first, "unknown key '" + key + "' in " + where);
    }
}

YAML::Node required(const fs::path& path, const YAML::Node& map, const std::string& key) {
    const YAML::Node node = map[key];
    if (!node.IsDefined()) fail(path, map, "missing key '" + key + "'");
    return node;
}

template <typename T>
T scalar(const fs::path& path, const YAML::Node& node, const std::string& what) {
    try {
        if (!node.IsScalar()) fail(path, node, what + " must be a scalar");
        return node.as<T>();
    } catch (const YAML::Exception&) {
        fail(path, node, "bad value for " + what);
    }
}

std::vector<double> number_list(const fs::path& path, const YAML::Node& node,
                                const std::string& what) {
    if (!node.IsSequence()) fail(path, node, what + " must be a list");
    std::vector<double> out;
    for (const auto& item : node) {
        out.push_back(scalar<double>(path, item, what));
        // yaml-cpp reads .nan and .inf as numbers: a NaN mean makes every patch score alike.
        if (!std::isfinite(out.back())) fail(path, item, what + " holds a non-finite value");
    }
    return out;
}

// Same checks for reading and writing; `where` prefixes the message.
std::string inconsistency(const ModelFile& m) {
    const std::size_t d = m.dims();
    if (d == 0) return "no features";
    if (m.method.empty()) return "empty method";
    if (m.standardization_mean.size() != d || m.standardization_scale.size() != d)
        return "standardization has " + std::to_string(m.standardization_mean.size()) + "/" +
               std::to_string(m.standardization_scale.size()) + " entries for " +
               std::to_string(d) + " features";
    for (const double s : m.standardization_scale)
        if (!(s > 0.0) || !std::isfinite(s)) return "standardization scale must be > 0";
    if (m.traversable.size() % d != 0 || m.obstacle.size() % d != 0)
        return "sample data is not a whole number of " + std::to_string(d) + "-feature rows";
    std::set<std::string> seen;
    for (const auto& s : m.settings)
        if (!seen.insert(s.key).second) return "duplicate setting '" + s.key + "'";
    return {};
}

// yaml-cpp scans a plain scalar character by character, about 0.1 us each, and the sample
// blobs are nearly all of a model file: with brightness augmentation a 20-frame model is
// 0.4-0.5 MB, and parsing it took 60-70 ms against 1 ms to decode its blobs. So the blobs are
// cut out of the text before it is parsed and put back by line: a line "<indent>data: <token>"
// whose token is only base64 characters keeps "data: """ (the same lines, so the same line
// numbers in errors), and the token goes to `blobs`. Any other spelling (quoted, folded, with a
// comment) is left to yaml-cpp.
std::string cut_blobs(const std::string& text, std::map<int, std::string>& blobs) {
    constexpr std::string_view kKey = "data: ";
    constexpr std::size_t kMinBlob = 64;  // shorter values are not worth it
    static const std::string base64 = std::string(kAlphabet) + "=";
    std::string out;
    out.reserve(text.size() / 8 + 256);
    int line = 1;
    for (std::size_t at = 0; at < text.size(); ++line) {
        std::size_t end = text.find('\n', at);
        if (end == std::string::npos) end = text.size();
        const std::string_view l(text.data() + at, end - at);
        const std::size_t indent = l.find_first_not_of(' ');
        const bool blob =
            indent != std::string_view::npos && l.substr(indent, kKey.size()) == kKey &&
            l.size() - indent - kKey.size() >= kMinBlob &&
            l.find_first_not_of(base64, indent + kKey.size()) == std::string_view::npos;
        if (blob) {
            blobs[line] = std::string(l.substr(indent + kKey.size()));
            out.append(l.substr(0, indent + kKey.size())).append("\"\"");
        } else {
            out.append(l);
        }
        if (end < text.size()) out.push_back('\n');
        at = end + 1;
    }
    return out;
}

void check_samples(const fs::path& path, const YAML::Node& node, std::size_t dims,
                   const std::string& name, const std::map<int, std::string>& blobs,
                   std::vector<float>& out) {
    check_keys(path, node, {"count", "data"}, "samples." + name);
    const auto count = scalar<long long>(path, required(path, node, "count"), "count");
    const YAML::Node data = required(path, node, "data");
    try {
        const auto cut = blobs.find(line_of(data));
        out = decode_floats_base64(cut != blobs.end() ? cut->second
                                                      : scalar<std::string>(path, data, "data"));
    } catch (const std::invalid_argument& e) {
        fail(path, data, std::string("samples.") + name + ".data: " + e.what());
    }
    if (count < 0 || out.size() != static_cast<std::size_t>(count) * dims)
        fail(path, data,
             "samples." + name + " holds " + std::to_string(out.size()) + " values, expected " +
                 std::to_string(count) + " x " + std::to_string(dims) + " features");
    for (const float v : out)
        if (!std::isfinite(v)) fail(path, data, "samples." + name + " holds a non-finite value");
}
}  // namespace

const ModelSetting* ModelFile::find_setting(const std::string& key) const {
    for (const auto& s : settings)
        if (s.key == key) return &s;
    return nullptr;
}

std::string encode_floats_base64(const std::vector<float>& values) {
    std::vector<std::uint8_t> bytes;
    bytes.reserve(values.size() * 4);
    for (const float v : values) {
        const auto u = std::bit_cast<std::uint32_t>(v);
        for (int b = 0; b < 4; ++b) bytes.push_back(static_cast<std::uint8_t>(u >> (8 * b)));
    }
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
        std::uint32_t chunk = static_cast<std::uint32_t>(bytes[i]) << 16;
        if (n > 1) chunk |= static_cast<std::uint32_t>(bytes[i + 1]) << 8;
        if (n > 2) chunk |= bytes[i + 2];
        out.push_back(kAlphabet[(chunk >> 18) & 63]);
        out.push_back(kAlphabet[(chunk >> 12) & 63]);
        out.push_back(n > 1 ? kAlphabet[(chunk >> 6) & 63] : '=');
        out.push_back(n > 2 ? kAlphabet[chunk & 63] : '=');
    }
    return out;
}

std::vector<float> decode_floats_base64(const std::string& text) {
    std::array<int, 256> value{};
    value.fill(-1);
    for (int i = 0; i < 64; ++i) value[static_cast<unsigned char>(kAlphabet[i])] = i;
    std::vector<std::uint8_t> bytes;
    bytes.reserve(text.size() / 4 * 3);
    std::uint32_t chunk = 0;
    int bits = 0;
    std::size_t padding = 0;
    for (const char ch : text) {
        if (ch == '=') {
            ++padding;
            continue;
        }
        if (ch == ' ' || ch == '\n' || ch == '\r' || ch == '\t') continue;
        const int v = value[static_cast<unsigned char>(ch)];
        if (v < 0 || padding > 0) throw std::invalid_argument("not base64");
        chunk = (chunk << 6) | static_cast<std::uint32_t>(v);
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            bytes.push_back(static_cast<std::uint8_t>(chunk >> bits));
        }
    }
    if (padding > 2 || bytes.size() % 4 != 0)
        throw std::invalid_argument("base64 payload is not a whole number of float32 values");
    std::vector<float> out(bytes.size() / 4);
    for (std::size_t i = 0; i < out.size(); ++i) {
        std::uint32_t u = 0;
        for (int b = 0; b < 4; ++b) u |= static_cast<std::uint32_t>(bytes[4 * i + b]) << (8 * b);
        out[i] = std::bit_cast<float>(u);
    }
    return out;
}

ModelFile read_model_file(const fs::path& path) {
    std::error_code ec;  // a name the system refuses (too long) is not found, not a crash
    if (!fs::exists(path, ec)) throw Error(path.string(), 0, "no such model file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path.string(), 0, "cannot open the model file");
    std::ostringstream text;
    text << in.rdbuf();
    std::map<int, std::string> blobs;  // see cut_blobs
    YAML::Node root;
    try {
        root = YAML::Load(cut_blobs(text.str(), blobs));
    } catch (const YAML::Exception& e) {
        throw Error(path.string(), e.mark.line + 1, "bad YAML: " + e.msg);
    }
    if (!root.IsMap()) throw Error(path.string(), 0, "not a monoscan model file");
    check_keys(path, root,
               {"format", "version", "method", "features", "settings", "standardization",
                "training", "samples"},
               "the model file");
    const auto format = scalar<std::string>(path, required(path, root, "format"), "format");
    if (format != kModelFormat)
        fail(path, root["format"], "format is '" + format + "', expected '" + kModelFormat + "'");
    const auto version = scalar<int>(path, required(path, root, "version"), "version");
    if (version < ModelFile::kOldestVersion || version > ModelFile::kVersion)
        fail(path, root["version"],
             "model file version " + std::to_string(version) + " is not supported (expected " +
                 std::to_string(ModelFile::kOldestVersion) + " to " +
                 std::to_string(ModelFile::kVersion) + ")");

    ModelFile m;
    m.version = version;
    m.method = scalar<std::string>(path, required(path, root, "method"), "method");
    const YAML::Node features = required(path, root, "features");
    if (!features.IsSequence() || features.size() == 0)
        fail(path, features, "features must be a non-empty list of names");
    for (const auto& f : features) m.features.push_back(scalar<std::string>(path, f, "feature"));

    const YAML::Node settings = required(path, root, "settings");
    if (!settings.IsMap()) fail(path, settings, "settings must be a map");
    for (const auto& kv : settings) {
        ModelSetting s;
        s.key = key_name(path, kv.first, "settings");
        s.value = scalar<std::string>(path, kv.second, "setting '" + s.key + "'");
        s.line = line_of(kv.second);
        if (m.find_setting(s.key)) fail(path, kv.first, "duplicate setting '" + s.key + "'");
        m.settings.push_back(std::move(s));
    }

    const YAML::Node standardization = required(path, root, "standardization");
    check_keys(path, standardization, {"mean", "scale"}, "standardization");
    m.standardization_mean =
        number_list(path, required(path, standardization, "mean"), "standardization.mean");
    m.standardization_scale =
        number_list(path, required(path, standardization, "scale"), "standardization.scale");
    if (m.standardization_mean.size() != m.dims() || m.standardization_scale.size() != m.dims())
        fail(path, standardization,
             "standardization has " + std::to_string(m.standardization_mean.size()) +
                 " entries but there are " + std::to_string(m.dims()) + " features");

    if (const YAML::Node training = root["training"]; training.IsDefined()) {
        check_keys(path, training, {"dataset", "frames", "frame_count"}, "training");
        if (training["dataset"])
            m.training_dataset = scalar<std::string>(path, training["dataset"], "dataset");
        if (training["frames"])
            m.training_frames = scalar<std::string>(path, training["frames"], "frames");
        if (training["frame_count"])
            m.training_frame_count = scalar<int>(path, training["frame_count"], "frame_count");
    }

    const YAML::Node samples = required(path, root, "samples");
    check_keys(path, samples, {"traversable", "obstacle"}, "samples");
    check_samples(path, required(path, samples, "traversable"), m.dims(), "traversable", blobs,
                  m.traversable);
    check_samples(path, required(path, samples, "obstacle"), m.dims(), "obstacle", blobs,
                  m.obstacle);
    if (const std::string bad = inconsistency(m); !bad.empty()) fail(path, root, bad);
    return m;
}

void write_model_file(const fs::path& path, const ModelFile& m) {
    if (const std::string bad = inconsistency(m); !bad.empty())
        throw std::invalid_argument("write_model_file: " + bad);
    YAML::Emitter out;
    out.SetDoublePrecision(17);
    out << YAML::BeginMap;
    out << YAML::Key << "format" << YAML::Value << kModelFormat;
    out << YAML::Key << "version" << YAML::Value << ModelFile::kVersion;
    out << YAML::Key << "method" << YAML::Value << m.method;
    out << YAML::Key << "features" << YAML::Value << YAML::Flow << m.features;
    out << YAML::Key << "settings" << YAML::Value << YAML::BeginMap;
    for (const auto& s : m.settings) out << YAML::Key << s.key << YAML::Value << s.value;
    out << YAML::EndMap;
    out << YAML::Key << "standardization" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "mean" << YAML::Value << YAML::Flow << m.standardization_mean;
    out << YAML::Key << "scale" << YAML::Value << YAML::Flow << m.standardization_scale;
    out << YAML::EndMap;
    out << YAML::Key << "training" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "dataset" << YAML::Value << m.training_dataset;
    out << YAML::Key << "frames" << YAML::Value << YAML::DoubleQuoted << m.training_frames;
    out << YAML::Key << "frame_count" << YAML::Value << m.training_frame_count;
    out << YAML::EndMap;
    out << YAML::Key << "samples" << YAML::Value << YAML::BeginMap;
    const auto blob = [&](const char* name, const std::vector<float>& values) {
        out << YAML::Key << name << YAML::Value << YAML::BeginMap;
        out << YAML::Key << "count" << YAML::Value << values.size() / m.dims();
        out << YAML::Key << "data" << YAML::Value << encode_floats_base64(values);
        out << YAML::EndMap;
    };
    blob("traversable", m.traversable);
    blob("obstacle", m.obstacle);
    out << YAML::EndMap;
    out << YAML::EndMap;
    if (!out.good()) throw std::invalid_argument("write_model_file: " + out.GetLastError());
    std::string text = out.c_str();
    text += '\n';
    write_file_atomic(path, text);
}

}  // namespace monoscan::io
