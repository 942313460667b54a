// cpsdrive::cli --json output: a command that prints figures writes them as one JSON document on
// stdout (and nothing else there), so `cpsdrive drive --json | python3 -m json.tool` works; key names
// carry their unit ("distance_m", "p50_us", "steps_per_second").
#pragma once

#include <iostream>
#include <nlohmann/json.hpp>

namespace cpsdrive::cli {

inline void print_json(const nlohmann::json& document) {
  std::cout << document.dump(2) << std::endl;
}

}  // namespace cpsdrive::cli
