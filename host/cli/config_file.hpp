// cpsdrive::cli configuration files: a command's options as "name = value" lines (the TOML subset
// `cpsdrive train --config FILE` reads and writes: one setting per line, # comments, strings quoted or
// bare, true / false for flags, an optional [command] header naming the command). The settings are
// spliced into the command line before parsing, so a file's values are checked exactly as typed flags,
// and a flag typed on the command line wins over the file's. No CLI11 here (args.cpp does the splice).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace cpsdrive::cli {

struct config_setting {
  int line = 0;
  bool foreign = false;  // from the section of another command the reader accepts (see below)
  std::string name;      // without the dashes: "lr"
  std::string value;     // unquoted
};

// Throws usage_error "<what>:<line>: <problem>" for a line that is not a setting, a header that names
// another command (but one of `foreign`: e.g. eval reads a [train] file, taking the settings the two
// share), or a setting given twice.
std::vector<config_setting> parse_config_text(std::string_view text, std::string_view command,
                                              const std::string& what,
                                              const std::vector<std::string>& foreign = {});

// "name = value" with the value quoted when it is not a plain number or word.
std::string config_line(const std::string& name, const std::string& value);

}  // namespace cpsdrive::cli
