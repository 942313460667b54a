// See dbc_reader.hpp. Statements are read line by line except CM_, which may span lines (a quoted
// string) and is collected up to its terminating ';'.
#include "dbc_reader.hpp"

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace cpsdrive::test {

namespace {

[[noreturn]] void fail(int line_no, const std::string& what, const std::string& line) {
  throw std::runtime_error("DBC line " + std::to_string(line_no) + ": " + what + ": " + line);
}

double to_double(const std::string& s, int line_no) {
  std::size_t used = 0;
  const double v = std::stod(s, &used);
  if (used != s.size()) fail(line_no, "bad number", s);
  return v;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split_ws(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  std::string w;
  while (in >> w) out.push_back(w);
  return out;
}

dbc_message* find_mutable(dbc_file& dbc, std::uint32_t id) {
  for (auto& m : dbc.messages) {
    if (m.id == id) return &m;
  }
  return nullptr;
}

}  // namespace

const dbc_signal* dbc_message::find_signal(const std::string& signal_name) const {
  for (const auto& s : signals) {
    if (s.name == signal_name) return &s;
  }
  return nullptr;
}

const dbc_message* dbc_file::find_message(std::uint32_t id) const {
  for (const auto& m : messages) {
    if (m.id == id) return &m;
  }
  return nullptr;
}

dbc_file parse_dbc(const std::string& text) {
  static const std::regex bo_re(R"re(^BO_\s+(\d+)\s+(\w+)\s*:\s*(\d+)\s+(\w+)\s*$)re");
  static const std::regex sg_re(
      R"re(^SG_\s+(\w+)\s*:\s*(\d+)\|(\d+)@([01])([+-])\s*\(\s*([^,\s]+)\s*,\s*([^)\s]+)\s*\)\s*)re"
      R"re(\[\s*([^|\s]+)\s*\|\s*([^\]\s]+)\s*\]\s*"([^"]*)"\s*(.*)$)re");
  static const std::regex ba_bo_re(R"re(^BA_\s+"(\w+)"\s+BO_\s+(\d+)\s+(.+?)\s*;$)re");
  static const std::regex ba_sg_re(R"re(^BA_\s+"(\w+)"\s+SG_\s+(\d+)\s+(\w+)\s+(.+?)\s*;$)re");
  static const std::regex ba_net_re(R"re(^BA_\s+"(\w+)"\s+([^\s;]+)\s*;$)re");
  static const std::regex ba_def_re(R"re(^BA_DEF_\s+(BO_\s+|SG_\s+|BU_\s+)?"(\w+)"\s+(.+?)\s*;$)re");
  static const std::regex val_re(R"re(^VAL_\s+(\d+)\s+(\w+)\s+(.*);$)re");
  static const std::regex val_item_re(R"re((-?\d+)\s+"([^"]*)")re");
  static const std::regex cm_bo_re(R"re(^CM_\s+BO_\s+(\d+)\s+"([^"]*)"\s*;$)re");
  static const std::regex cm_sg_re(R"re(^CM_\s+SG_\s+(\d+)\s+(\w+)\s+"([^"]*)"\s*;$)re");

  dbc_file dbc;
  std::istringstream in(text);
  std::string raw_line;
  int line_no = 0;
  dbc_message* current = nullptr;
  while (std::getline(in, raw_line)) {
    ++line_no;
    std::string line = trim(raw_line);
    if (line.empty()) {
      current = nullptr;  // a blank line ends a BO_ block
      continue;
    }
    // Statements with quoted strings may continue on later lines: collect up to the closing ';'.
    if (line.rfind("CM_", 0) == 0 || line.rfind("VERSION", 0) == 0) {
      auto quotes = std::count(line.begin(), line.end(), '"');
      while (quotes % 2 != 0 && std::getline(in, raw_line)) {
        ++line_no;
        line += "\n" + raw_line;
        quotes = std::count(line.begin(), line.end(), '"');
      }
      line = trim(line);
    }
    std::smatch m;
    if (line.rfind("VERSION", 0) == 0) {
      const auto q1 = line.find('"');
      const auto q2 = line.rfind('"');
      if (q1 == std::string::npos || q2 == q1) fail(line_no, "bad VERSION", line);
      dbc.version = line.substr(q1 + 1, q2 - q1 - 1);
    } else if (line.rfind("BS_:", 0) == 0) {
      const auto words = split_ws(line.substr(4));
      if (!words.empty()) dbc.bit_rate = static_cast<std::uint32_t>(std::stoul(words[0]));
    } else if (line.rfind("BU_:", 0) == 0) {
      dbc.nodes = split_ws(line.substr(4));
    } else if (line.rfind("BO_ ", 0) == 0) {
      if (!std::regex_match(line, m, bo_re)) fail(line_no, "bad BO_", line);
      dbc_message msg;
      msg.id = static_cast<std::uint32_t>(std::stoul(m[1]));
      msg.name = m[2];
      msg.dlc = std::stoi(m[3]);
      msg.sender = m[4];
      if (dbc.find_message(msg.id) != nullptr) fail(line_no, "duplicate message id", line);
      dbc.messages.push_back(msg);
      current = &dbc.messages.back();
    } else if (line.rfind("SG_ ", 0) == 0) {
      if (current == nullptr) fail(line_no, "SG_ outside a BO_ block", line);
      if (!std::regex_match(line, m, sg_re)) fail(line_no, "bad SG_", line);
      dbc_signal s;
      s.name = m[1];
      s.start_bit = std::stoi(m[2]);
      s.length = std::stoi(m[3]);
      s.little_endian = m[4] == "1";
      s.is_signed = m[5] == "-";
      s.factor = to_double(m[6], line_no);
      s.offset = to_double(m[7], line_no);
      s.min = to_double(m[8], line_no);
      s.max = to_double(m[9], line_no);
      s.unit = m[10];
      std::string receivers = m[11];
      for (char& c : receivers) {
        if (c == ',') c = ' ';
      }
      s.receivers = split_ws(receivers);
      if (current->find_signal(s.name) != nullptr) fail(line_no, "duplicate signal", line);
      current->signals.push_back(s);
    } else if (line.rfind("CM_ ", 0) == 0) {
      if (std::regex_match(line, m, cm_bo_re)) {
        dbc_message* msg = find_mutable(dbc, static_cast<std::uint32_t>(std::stoul(m[1])));
        if (msg == nullptr) fail(line_no, "CM_ for an unknown message", line);
        msg->comment = m[2];
      } else if (std::regex_match(line, m, cm_sg_re)) {
        dbc_message* msg = find_mutable(dbc, static_cast<std::uint32_t>(std::stoul(m[1])));
        if (msg == nullptr) fail(line_no, "CM_ for an unknown message", line);
        bool found = false;
        for (auto& s : msg->signals) {
          if (s.name == m[2]) {
            s.comment = m[3];
            found = true;
          }
        }
        if (!found) fail(line_no, "CM_ for an unknown signal", line);
      }
      // network and node comments are accepted and ignored
    } else if (line.rfind("BA_DEF_DEF_", 0) == 0) {
      // defaults: not needed
    } else if (line.rfind("BA_DEF_ ", 0) == 0) {
      if (!std::regex_match(line, m, ba_def_re)) fail(line_no, "bad BA_DEF_", line);
      dbc.attribute_defs[m[2]] = m[3];
    } else if (line.rfind("BA_ ", 0) == 0) {
      if (std::regex_match(line, m, ba_bo_re)) {
        dbc_message* msg = find_mutable(dbc, static_cast<std::uint32_t>(std::stoul(m[2])));
        if (msg == nullptr) fail(line_no, "BA_ for an unknown message", line);
        if (dbc.attribute_defs.count(m[1]) == 0) fail(line_no, "BA_ of an undefined attribute", line);
        msg->attributes[m[1]] = m[3];
      } else if (std::regex_match(line, m, ba_sg_re)) {
        dbc_message* msg = find_mutable(dbc, static_cast<std::uint32_t>(std::stoul(m[2])));
        if (msg == nullptr) fail(line_no, "BA_ for an unknown message", line);
        if (dbc.attribute_defs.count(m[1]) == 0) fail(line_no, "BA_ of an undefined attribute", line);
        dbc_signal* sig = nullptr;
        for (auto& s : msg->signals) {
          if (s.name == m[3]) sig = &s;
        }
        if (sig == nullptr) fail(line_no, "BA_ for an unknown signal", line);
        sig->attributes[m[1]] = m[4];
      } else if (std::regex_match(line, m, ba_net_re)) {
        if (dbc.attribute_defs.count(m[1]) == 0) fail(line_no, "BA_ of an undefined attribute", line);
        std::string v = m[2];
        if (v.size() >= 2 && v.front() == '"' && v.back() == '"') v = v.substr(1, v.size() - 2);
        dbc.attributes[m[1]] = v;
      } else {
        fail(line_no, "bad BA_", line);
      }
    } else if (line.rfind("VAL_ ", 0) == 0) {
      if (!std::regex_match(line, m, val_re)) fail(line_no, "bad VAL_", line);
      dbc_message* msg = find_mutable(dbc, static_cast<std::uint32_t>(std::stoul(m[1])));
      if (msg == nullptr) fail(line_no, "VAL_ for an unknown message", line);
      dbc_signal* sig = nullptr;
      for (auto& s : msg->signals) {
        if (s.name == m[2]) sig = &s;
      }
      if (sig == nullptr) fail(line_no, "VAL_ for an unknown signal", line);
      const std::string items = m[3];
      for (std::sregex_iterator it(items.begin(), items.end(), val_item_re), end; it != end; ++it) {
        sig->values[std::stoll((*it)[1])] = (*it)[2];
      }
    }
    // NS_ block entries, VAL_TABLE_, SIG_VALTYPE_ and others are skipped.
  }
  return dbc;
}

dbc_file load_dbc(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open DBC file " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return parse_dbc(text.str());
}

}  // namespace cpsdrive::test
