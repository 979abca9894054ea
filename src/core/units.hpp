#pragma once
// Unit constants every module uses, defined once (so no file needs its own copy).

#include <limits>
#include <numbers>

namespace monoscan {

inline constexpr double kDeg = std::numbers::pi / 180.0;  ///< radians per degree: 30 * kDeg
inline constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace monoscan
