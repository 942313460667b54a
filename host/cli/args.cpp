#include "cli/args.hpp"

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace cpsdrive::cli {
namespace {

std::string in_quotes(const std::string& s) {
  return "'" + s + "'";
}

// The whole text as T, or nothing: no sign for unsigned, no base prefixes, no trailing characters.
template <typename T>
bool parse_whole(const std::string& text, T& out) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return !text.empty() && ec == std::errc{} && end == text.data() + text.size();
}

CLI::Validator integer_in(std::int64_t min, std::int64_t max) {
  const std::string range = "[" + std::to_string(min) + ", " + std::to_string(max) + "]";
  return CLI::Validator(
      [min, max, range](std::string& text) -> std::string {
        std::int64_t v = 0;
        if (!parse_whole(text, v)) {
          // A long run of digits is a number, just too large for 64 bits: say "not in range".
          const bool digits = !text.empty() && text.find_first_not_of("-0123456789") == std::string::npos &&
                              text.find('-', 1) == std::string::npos && text != "-";
          return digits ? "value " + text + " not in range " + range
                        : "value " + in_quotes(text) + " is not an integer";
        }
        if (v < min || v > max) return "value " + text + " not in range " + range;
        return {};
      },
      range, "integer_in");
}

CLI::Validator whole_number_check() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t v = 0;
        if (parse_whole(text, v)) return {};
        if (!text.empty() && text.find_first_not_of("0123456789") == std::string::npos) {
          return "value " + text + " does not fit 64 bits";
        }
        return "value " + in_quotes(text) + " is not a non-negative integer";
      },
      "", "whole_number");
}

CLI::Validator real_in(double min, double max) {
  std::ostringstream r;
  r << std::setprecision(12) << "[" << min << ", " << max << "]";  // 1e6 as 1000000
  const std::string range = r.str();
  return CLI::Validator(
      [min, max, range](std::string& text) -> std::string {
        double v = 0.0;
        if (!parse_whole(text, v) || !std::isfinite(v))
          return "value " + in_quotes(text) + " is not a number";
        if (v < min || v > max) return "value " + text + " not in range " + range;
        return {};
      },
      range, "real_in");
}

CLI::Validator one_of(const std::vector<std::string>& allowed) {
  std::string list;
  for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
  return CLI::Validator(
      [allowed, list](std::string& text) -> std::string {
        for (const std::string& a : allowed) {
          if (text == a) return {};
        }
        return "unknown value " + in_quotes(text) + " (one of: " + list + ")";
      },
      "{" + list + "}", "one_of");
}

CLI::Validator not_empty() {
  return CLI::Validator(
      [](std::string& text) -> std::string { return text.empty() ? "the value must not be empty" : ""; }, "",
      "not_empty");
}

}  // namespace

void option_set::footer(const std::string& text) {
  app_.footer(text);
}

void option_set::integer(const std::string& name, int& value, std::int64_t min, std::int64_t max,
                         const std::string& type, const std::string& help) {
  app_.add_option(name, value, help)->type_name(type)->check(integer_in(min, max))->capture_default_str();
}

void option_set::integer(const std::string& name, std::size_t& value, std::int64_t min, std::int64_t max,
                         const std::string& type, const std::string& help) {
  app_.add_option(name, value, help)->type_name(type)->check(integer_in(min, max))->capture_default_str();
}

void option_set::whole_number(const std::string& name, std::uint64_t& value, const std::string& type,
                              const std::string& help) {
  app_.add_option(name, value, help)->type_name(type)->check(whole_number_check())->capture_default_str();
}

void option_set::real(const std::string& name, double& value, double min, double max, const std::string& type,
                      const std::string& help) {
  app_.add_option(name, value, help)->type_name(type)->check(real_in(min, max))->capture_default_str();
}

void option_set::choice(const std::string& name, std::string& value, const std::vector<std::string>& allowed,
                        const std::string& type, const std::string& help, bool required) {
  CLI::Option* o = app_.add_option(name, value, help)->type_name(type)->check(one_of(allowed));
  if (required) {
    o->required();
  } else {
    o->capture_default_str();
  }
}

void option_set::text(const std::string& name, std::string& value, const std::string& type,
                      const std::string& help, bool required) {
  CLI::Option* o = app_.add_option(name, value, help)->type_name(type)->check(not_empty());
  if (required) {
    o->required();
  } else if (!value.empty()) {
    o->capture_default_str();
  }
}

void option_set::checked_text(const std::string& name, std::string& value, const std::string& type,
                              const std::string& help, text_check check) {
  app_.add_option(name, value, help)
      ->type_name(type)
      ->check(CLI::Validator([check](std::string& text) { return check(text); }, "", name))
      ->capture_default_str();
}

void option_set::flag(const std::string& name, bool& value, const std::string& help) {
  app_.add_flag(name, value, help);
}

void option_set::positionals(const std::string& name, std::vector<std::string>& values,
                             const std::string& type, const std::string& help) {
  app_.add_option(name, values, help)->type_name(type);
}

}  // namespace cpsdrive::cli
