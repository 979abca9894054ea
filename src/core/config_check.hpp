#pragma once
// The checks the modules' config validate() functions share: one message format
// ("<prefix><field>: <rule>") and one meaning of positive / non-negative (finite numbers only).

#include <cmath>
#include <stdexcept>
#include <string>

namespace monoscan::config_check {

inline bool positive(double v) { return std::isfinite(v) && v > 0.0; }
inline bool non_negative(double v) { return std::isfinite(v) && v >= 0.0; }

/// Throws std::invalid_argument("<prefix><field>: <rule>") unless `ok`.
inline void require(bool ok, const char* prefix, const char* field, const char* rule) {
    if (!ok) throw std::invalid_argument(std::string(prefix) + field + ": " + rule);
}

}  // namespace monoscan::config_check
