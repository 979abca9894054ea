#pragma once
// yaml-cpp helpers shared by io's YAML readers (include from io's .cpp files only: yaml-cpp is
// a private dependency). Every helper throws monoscan::Error naming the file and the node's
// line, so all YAML formats report bad input the same way.

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace monoscan::io {

/// 1-based line of a node (0 when yaml-cpp does not know it).
int yaml_line(const YAML::Node& node);
/// Parses a whole YAML file; syntax errors become monoscan::Error with the line.
YAML::Node load_yaml_file(const std::string& file);
/// A finite number (strict: "1e3" yes, ".nan", "nan", "12abc" no).
double yaml_number(const YAML::Node& node, const std::string& file, const std::string& what);
/// A scalar's text; a null node ("key:" with nothing) gives "".
std::string yaml_string(const YAML::Node& node, const std::string& file, const std::string& what);
/// A list of finite numbers.
std::vector<double> yaml_number_list(const YAML::Node& node, const std::string& file,
                                     const std::string& what);

}  // namespace monoscan::io
