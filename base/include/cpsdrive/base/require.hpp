// cpsdrive::base argument checks: a checker carries the name of what it checks, so every message says
// where the bad value came from, and the message is built only when the check fails.
//
//   constexpr base::arg_check require{"cpsdrive::sim world"};
//   require(dt > 0, "dt must be positive");           // "cpsdrive::sim world: dt must be positive"
//   constexpr base::arg_check field{"idm_params"};
//   field(p.a > 0, "a", "> 0");                       // "idm_params.a must be > 0"
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace cpsdrive::base {

class arg_check {
 public:
  constexpr explicit arg_check(std::string_view context) : context_(context) {}

  // Throws std::invalid_argument("<context>: <what>") unless ok.
  void operator()(bool ok, std::string_view what) const {
    if (!ok) fail(std::string(context_).append(": ").append(what));
  }

  // Throws std::invalid_argument("<context>.<field> must be <rule>") unless ok.
  void operator()(bool ok, std::string_view field, std::string_view rule) const {
    if (!ok) fail(std::string(context_).append(".").append(field).append(" must be ").append(rule));
  }

 private:
  [[noreturn]] static void fail(const std::string& message) { throw std::invalid_argument(message); }

  std::string_view context_;
};

}  // namespace cpsdrive::base
