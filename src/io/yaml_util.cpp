#include "io/yaml_util.hpp"

#include "core/error.hpp"
#include "io/text.hpp"

namespace monoscan::io {

int yaml_line(const YAML::Node& node) {
    const int line = node.Mark().line;
    return line >= 0 ? line + 1 : 0;
}

YAML::Node load_yaml_file(const std::string& file) {
    require_file(file);
    try {
        return YAML::LoadFile(file);
    } catch (const YAML::Exception& e) {
        throw Error(file, e.mark.line >= 0 ? e.mark.line + 1 : 0, "YAML: " + e.msg);
    }
}

double yaml_number(const YAML::Node& node, const std::string& file, const std::string& what) {
    if (!node.IsScalar()) throw Error(file, yaml_line(node), what + ": expected a number");
    return parse_finite(trim(node.Scalar()), file, yaml_line(node), what);
}

std::string yaml_string(const YAML::Node& node, const std::string& file, const std::string& what) {
    if (node.IsNull()) return "";
    if (!node.IsScalar()) throw Error(file, yaml_line(node), what + ": expected text");
    return node.Scalar();
}

std::vector<double> yaml_number_list(const YAML::Node& node, const std::string& file,
                                     const std::string& what) {
    if (!node.IsSequence()) throw Error(file, yaml_line(node), what + ": expected a list");
    std::vector<double> values;
    for (const auto& item : node) values.push_back(yaml_number(item, file, what));
    return values;
}

}  // namespace monoscan::io
