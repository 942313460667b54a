#include "cli/args.hpp"

#include "cli/config_file.hpp"
#include "cpsdrive/base/read_file.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <iomanip>
#include <map>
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

namespace {

// The foreign section each command's --config accepts and the settings it takes from it (set up
// before parsing, read by main()).
struct foreign_config {
  std::string section;
  std::vector<std::string> shared;
};
std::map<const CLI::App*, foreign_config>& foreign_configs() {
  static std::map<const CLI::App*, foreign_config> configs;
  return configs;
}

}  // namespace

void option_set::config_file(std::string& path, const std::string& foreign_section,
                             const std::vector<std::string>& shared) {
  std::string help =
      "read options from FILE (\"name = value\" lines; options given here win; see docs/cli.md)";
  if (!foreign_section.empty())
    help += "; also a `" + foreign_section + "` config.toml (the settings they share)";
  app_.add_option("--config", path, help)->type_name("FILE")->check(not_empty());
  foreign_configs()[&app_] = {foreign_section, shared};
}

namespace {

bool given_on_line(const std::vector<std::string>& args, const std::string& option) {
  return std::any_of(args.begin() + 1, args.end(),
                     [&](const std::string& a) { return a == option || a.rfind(option + "=", 0) == 0; });
}

// A flag takes no value (CLI11 2.1 gives flags a type size of 1 but expects no items).
bool is_flag(const CLI::Option& o) {
  return o.get_items_expected_max() == 0;
}

}  // namespace

std::vector<std::string> with_config_settings(const CLI::App& command, const std::vector<std::string>& args) {
  if (command.get_option_no_throw("--config") == nullptr) return args;
  std::string path;
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "--config" && i + 1 < args.size()) path = args[i + 1];
    if (args[i].rfind("--config=", 0) == 0) path = args[i].substr(9);
  }
  if (path.empty()) return args;  // absent (or without a value: CLI11 says so)
  std::string text;
  try {
    text = base::read_file(path, "--config '" + path + "'", std::size_t{1} << 20);
  } catch (const std::runtime_error& e) {
    throw usage_error(e.what());
  }
  const auto found = foreign_configs().find(&command);
  const foreign_config foreign = found == foreign_configs().end() ? foreign_config{} : found->second;
  const std::vector<config_setting> settings = parse_config_text(
      text, command.get_name(), path,
      foreign.section.empty() ? std::vector<std::string>{} : std::vector<std::string>{foreign.section});
  std::vector<std::string> out{args.front()};
  for (const config_setting& s : settings) {
    const std::string option = "--" + s.name;
    const CLI::Option* o = command.get_option_no_throw(option);
    if (s.foreign && std::find(foreign.shared.begin(), foreign.shared.end(), s.name) == foreign.shared.end())
      continue;  // a setting of the other command only
    if (o == nullptr || s.name == "config" || s.name == "help") {
      throw usage_error(path + ":" + std::to_string(s.line) + ": unknown setting '" + s.name +
                        "' (cpsdrive " + command.get_name() + " has no " + option + ")");
    }
    if (given_on_line(args, option)) continue;
    if (is_flag(*o)) {
      if (s.value != "true" && s.value != "false") {
        throw usage_error(path + ":" + std::to_string(s.line) + ": '" + s.name +
                          "' is a switch: true or false, not '" + s.value + "'");
      }
      if (s.value == "true") out.push_back(option);
    } else {
      out.push_back(option);
      out.push_back(s.value);
    }
  }
  out.insert(out.end(), args.begin() + 1, args.end());
  return out;
}

std::string effective_config(const CLI::App& command, const std::vector<std::string>& except) {
  std::string out = "# cpsdrive " + command.get_name() + " settings (read back with --config)\n[" +
                    command.get_name() + "]\n";
  for (const CLI::Option* o : command.get_options()) {
    if (o->get_positional() || o->get_lnames().empty()) continue;
    const std::string& name = o->get_lnames().front();
    if (name == "help" || name == "config" || std::find(except.begin(), except.end(), name) != except.end())
      continue;
    std::string value;
    if (is_flag(*o)) {
      value = o->count() > 0 ? "true" : "false";
    } else if (o->count() > 0) {
      value = o->results().front();
    } else {
      value = o->get_default_str();
      if (value.empty()) continue;  // no default and not given (e.g. --demos): nothing to say
    }
    out += config_line(name, value) + "\n";
  }
  return out;
}

}  // namespace cpsdrive::cli
