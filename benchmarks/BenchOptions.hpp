#pragma once
// Command-line options of the benchmark programs. Every value is parsed
// whole (slosh::parse_number, parse_integer), so that a typo ("--threads 2x",
// "--duration 0,3") or an option without its value stops the program with
// the option named, instead of running with 0 or the scene's own setting.

#include "shipdynamics/SceneSection.hpp"

#include <climits>
#include <cmath>
#include <stdexcept>
#include <string>

namespace slosh::bench {

/// The value that follows the option argv[i]; throws where there is none.
inline std::string option_value(int argc, char** argv, int i) {
  if (i + 1 >= argc) throw std::invalid_argument(std::string(argv[i]) + ": expected a value after it");
  return argv[i + 1];
}

/// A finite decimal number.
inline double option_number(const std::string& option, const std::string& text) {
  double v = 0;
  if (!slosh::parse_number(text, v) || !std::isfinite(v))
    throw std::invalid_argument(option + ": expected a number, got '" + text + "'");
  return v;
}

/// A decimal integer within int.
inline int option_integer(const std::string& option, const std::string& text) {
  long long v = 0;
  if (!slosh::parse_integer(text, v) || v < INT_MIN || v > INT_MAX)
    throw std::invalid_argument(option + ": expected an integer, got '" + text + "'");
  return static_cast<int>(v);
}

}  // namespace slosh::bench
