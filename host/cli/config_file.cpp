#include "cli/config_file.hpp"

#include <algorithm>
#include <cctype>
#include <sstream>

#include "cli/args.hpp"

namespace cpsdrive::cli {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front())) != 0) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())) != 0) s.remove_suffix(1);
  return s;
}

bool plain(std::string_view v) {
  return !v.empty() && std::all_of(v.begin(), v.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '.' || c == '-' || c == '+' || c == '_';
  });
}

}  // namespace

std::vector<config_setting> parse_config_text(std::string_view text, std::string_view command,
                                              const std::string& what,
                                              const std::vector<std::string>& foreign) {
  std::vector<config_setting> out;
  int line_no = 0;
  bool in_foreign = false;
  // Messages are streamed: GCC 12's -Wrestrict misreads chains of string + on string_views.
  const auto fail = [&](const auto&... parts) {
    std::ostringstream m;
    m << what << ":" << line_no << ": ";
    (m << ... << parts);
    throw usage_error(m.str());
  };
  while (!text.empty()) {
    ++line_no;
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
    // A comment runs from '#' outside quotes to the end of the line.
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
      if (line[i] == '"') quoted = !quoted;
      if (line[i] == '#' && !quoted) {
        line = line.substr(0, i);
        break;
      }
    }
    line = trim(line);
    if (line.empty()) continue;
    if (line.front() == '[') {
      if (line.back() != ']') fail("a section header must end with ']'");
      const std::string_view section = trim(line.substr(1, line.size() - 2));
      in_foreign = section != command;
      if (in_foreign && std::find(foreign.begin(), foreign.end(), section) == foreign.end())
        fail("section [", section, "] is not this command's ([", command, "])");
      continue;
    }
    const std::size_t eq = line.find('=');
    if (eq == std::string_view::npos) fail("expected 'name = value', got '", line, "'");
    const std::string_view name = trim(line.substr(0, eq));
    std::string_view value = trim(line.substr(eq + 1));
    if (name.empty() || name.front() == '-' || !plain(name)) {
      fail("'", name, "' is not a setting name (write lr = 0.001, not --lr = 0.001)");
    }
    if (value.size() >= 2 && value.front() == '"' && value.back() == '"') {
      value = value.substr(1, value.size() - 2);
    } else if (!value.empty() && (value.front() == '"' || value.back() == '"')) {
      fail("unbalanced quotes in the value of '", name, "'");
    }
    if (value.empty()) fail("'", name, "' has no value");
    for (const config_setting& s : out) {
      if (s.name == name) {
        fail("'", name, "' is set twice (first on line ", s.line, ")");
      }
    }
    out.push_back({line_no, in_foreign, std::string(name), std::string(value)});
  }
  return out;
}

std::string config_line(const std::string& name, const std::string& value) {
  return name + " = " + (plain(value) ? value : "\"" + value + "\"");
}

}  // namespace cpsdrive::cli
