#include "io/train_config.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "core/error.hpp"
#include "io/pixellaser_settings.hpp"
#include "io/text.hpp"
#include "io/yaml_util.hpp"

namespace monoscan::io {

namespace {

// Why a key of the table is not a training setting, for the error line.
std::string not_a_training_key(const SettingField& field) {
    return field.role == SettingRole::scan ? " (a scan's option: the dataset gives it)"
                                           : " (learned by training, not set)";
}

}  // namespace

TrainConfigFile read_train_config(const std::filesystem::path& path) {
    const std::string p = path.string();
    const YAML::Node root = load_yaml_file(p);
    if (!root.IsMap())
        throw Error(p, yaml_line(root),
                    "a train config is a mapping of setting keys to values (e.g. "
                    "'knn.neighbors: 5'), not " +
                        std::string(root.IsSequence() ? "a list"
                                    : root.IsNull()   ? "empty"
                                                      : "a single value"));
    TrainConfigFile out;
    pipeline::PixelLaserModel scratch;
    for (const auto& item : root) {
        const int line = yaml_line(item.first);
        if (!item.first.IsScalar()) throw Error(p, line, "a key must be a setting's name");
        const std::string key = item.first.Scalar();
        const YAML::Node& value = item.second;
        const bool repeated = (key == "features" && out.features) ||
                              std::any_of(out.settings.begin(), out.settings.end(),
                                          [&key](const ModelSetting& s) { return s.key == key; });
        if (repeated) throw Error(p, line, key + ": given twice");
        if (!value.IsScalar())
            throw Error(p, line,
                        key + ": expected a value" +
                            (value.IsMap() ? " (keys are dotted: write '" + key +
                                                 ".<name>: value', e.g. 'knn.neighbors: 5')"
                                           : std::string()));
        if (key == "features") {
            out.features = value.Scalar();
            continue;
        }
        const SettingField* field = find_pixellaser_setting(key);
        if (field == nullptr) throw Error(p, line, "unknown key '" + key + "'");
        if (!field->in_config_file())
            throw Error(p, line,
                        "'" + key + "' is not a training setting" + not_a_training_key(*field));
        const std::string text(trim(value.Scalar()));
        field->set(scratch, text, p, line);  // the type; throws naming the key and line
        if (!std::holds_alternative<BoolRef>(field->ref) &&
            !std::holds_alternative<SnapEdgeRef>(field->ref)) {
            const std::string problem = field->range_problem(parse_finite(text, p, line, key));
            if (!problem.empty()) throw Error(p, line, key + ": " + problem);
        }
        out.settings.push_back({key, text, line});
    }
    try {
        scratch.config.validate();
    } catch (const std::invalid_argument& e) {
        throw Error(p, line_named_by(e.what(), out.settings), e.what());
    }
    return out;
}

std::string train_config_yaml(const pipeline::PixelLaserModel& model, const std::string& features) {
    std::string y =
        "# monoscan train --config: PixelLaser training settings (docs/cli.md, train --config)\n"
        "features: " +
        features + "\n";
    for (const SettingField& field : pixellaser_settings())
        if (field.in_config_file()) y += std::string(field.key) + ": " + field.text(model) + "\n";
    return y;
}

}  // namespace monoscan::io
