// A small DBC reader for the consistency tests: enough of the format for the cpsdrive DBC (VERSION,
// BS_, BU_, BO_, SG_, CM_, BA_DEF_, BA_, VAL_), written independently of the codec so the test
// compares two descriptions rather than one description with itself. Unknown sections are skipped;
// a malformed BO_/SG_/BA_/VAL_ line is an error (std::runtime_error with the line number).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace cpsdrive::test {

struct dbc_signal {
  std::string name;
  int start_bit = 0;
  int length = 0;
  bool little_endian = true;  // @1 (Intel) / @0 (Motorola)
  bool is_signed = false;
  double factor = 1.0;
  double offset = 0.0;
  double min = 0.0;
  double max = 0.0;
  std::string unit;
  std::vector<std::string> receivers;
  std::map<std::int64_t, std::string> values;     // VAL_
  std::map<std::string, std::string> attributes;  // BA_ ... SG_ <id> <signal> value
  std::string comment;
};

struct dbc_message {
  std::uint32_t id = 0;
  std::string name;
  int dlc = 0;
  std::string sender;
  std::vector<dbc_signal> signals;
  std::map<std::string, std::string> attributes;  // BA_ ... BO_ <id> value
  std::string comment;

  const dbc_signal* find_signal(const std::string& signal_name) const;
};

struct dbc_file {
  std::string version;
  std::optional<std::uint32_t> bit_rate;  // BS_
  std::vector<std::string> nodes;         // BU_
  std::vector<dbc_message> messages;
  std::map<std::string, std::string> attribute_defs;  // name -> definition text
  std::map<std::string, std::string> attributes;      // network attributes

  const dbc_message* find_message(std::uint32_t id) const;
};

dbc_file parse_dbc(const std::string& text);
dbc_file load_dbc(const std::string& path);

}  // namespace cpsdrive::test
