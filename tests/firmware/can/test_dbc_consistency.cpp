// The DBC (firmware/can/cpsdrive.dbc) and the tables generated from it (can_db.h) describe the same
// message set, read by an independent reader (dbc_reader: not canmatrix, which the generator uses), in
// both directions: every DBC message and signal is in the tables with the same layout, scaling,
// range, unit, sender/receiver, cycle time and E2E DataID, and nothing in the tables is missing from
// the DBC. A second test shows that the comparison does catch a difference.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cpsdrive/fw/can_messages.h"
#include "dbc_reader.hpp"

using namespace cpsdrive::fw;
using cpsdrive::test::dbc_file;

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in.good());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string hex(std::uint32_t v) {
  std::ostringstream s;
  s << "0x" << std::hex << v;
  return s.str();
}

// Every difference between the DBC and the codec tables, one line each (empty = consistent).
std::vector<std::string> compare(const dbc_file& dbc) {
  std::vector<std::string> diff;
  auto expect = [&diff](bool ok, const std::string& what) {
    if (!ok) diff.push_back(what);
  };
  expect(dbc.bit_rate.has_value() && *dbc.bit_rate == 500000, "BS_ bit rate is not 500000");
  expect(dbc.attributes.count("Baudrate") == 1 && dbc.attributes.at("Baudrate") == "500000",
         "network attribute Baudrate is not 500000");
  expect(dbc.nodes == std::vector<std::string>{"HOST", "ECU"}, "BU_ is not HOST ECU");

  // Codec -> DBC.
  for (const message_desc& m : message_table) {
    const auto* dm = dbc.find_message(m.id);
    if (dm == nullptr) {
      diff.push_back(std::string("message ") + m.name + " " + hex(m.id) + " missing from the DBC");
      continue;
    }
    const std::string mn = m.name;
    expect(dm->name == mn, mn + ": DBC name " + dm->name);
    expect(dm->dlc == m.dlc, mn + ": DBC DLC " + std::to_string(dm->dlc));
    expect(dm->sender == node_name(m.sender), mn + ": DBC sender " + dm->sender);
    const std::string receiver = node_name(m.sender == node::host ? node::ecu : node::host);
    const auto cycle = dm->attributes.find("GenMsgCycleTime");
    expect(cycle != dm->attributes.end() && cycle->second == std::to_string(m.cycle_ms),
           mn + ": GenMsgCycleTime differs");
    const auto data_id = dm->attributes.find("E2EDataID");
    if (m.e2e) {
      expect(data_id != dm->attributes.end() && data_id->second == std::to_string(m.data_id),
             mn + ": E2EDataID differs");
    } else {
      expect(data_id == dm->attributes.end(), mn + ": E2EDataID on an unprotected message");
    }
    expect(!dm->comment.empty(), mn + ": no CM_ comment");
    for (std::size_t i = 0; i < m.signal_count; ++i) {
      const signal_desc& s = signal_table[m.first_signal + i];
      const std::string sn = mn + "." + s.name;
      const auto* ds = dm->find_signal(s.name);
      if (ds == nullptr) {
        diff.push_back(sn + " missing from the DBC");
        continue;
      }
      expect(ds->start_bit == s.start_bit, sn + ": start bit " + std::to_string(ds->start_bit));
      expect(ds->length == s.length, sn + ": length " + std::to_string(ds->length));
      expect(ds->little_endian == (s.order == byte_order::intel), sn + ": byte order");
      expect(ds->is_signed == s.is_signed, sn + ": signedness");
      // Exact: the same decimal text parses to the same double on both sides.
      expect(ds->factor == s.factor, sn + ": factor " + std::to_string(ds->factor));
      expect(ds->offset == s.offset, sn + ": offset " + std::to_string(ds->offset));
      expect(ds->min == s.min, sn + ": min " + std::to_string(ds->min));
      expect(ds->max == s.max, sn + ": max " + std::to_string(ds->max));
      expect(ds->unit == s.unit, sn + ": unit \"" + ds->unit + "\"");
      expect(ds->receivers == std::vector<std::string>{receiver}, sn + ": receivers");
      // The generator's exact raw limits agree with this reader's doubles (when the scaling agrees at
      // all: a changed factor is one difference, reported above).
      if (ds->factor == s.factor && ds->offset == s.offset) {
        expect(s.raw_min == std::llround((ds->min - ds->offset) / ds->factor), sn + ": raw_min");
        expect(s.raw_max == std::llround((ds->max - ds->offset) / ds->factor), sn + ": raw_max");
      }
      const auto obs = ds->attributes.find("ObservationIndex");
      expect((obs == ds->attributes.end() ? -1 : std::stoi(obs->second)) == s.observation_index,
             sn + ": ObservationIndex differs");
      if (s.none_raw >= 0) {
        expect(ds->values.count(s.none_raw) == 1, sn + ": no VAL_ for the none value");
      }
      // A VAL_ table must not name raw values the codec rejects.
      for (const auto& [raw, name] : ds->values) {
        expect(raw == s.none_raw || (raw >= signal_raw_min(s) && raw <= signal_raw_max(s)),
               sn + ": VAL_ " + std::to_string(raw) + " " + name + " outside the range");
      }
    }
    // DBC -> codec, signals of this message.
    for (const auto& ds : dm->signals) {
      bool found = false;
      for (std::size_t i = 0; i < m.signal_count; ++i)
        found |= ds.name == signal_table[m.first_signal + i].name;
      expect(found, mn + "." + ds.name + " is in the DBC but not in the codec");
    }
  }
  // DBC -> codec, messages.
  for (const auto& dm : dbc.messages) {
    expect(find_message(dm.id) != nullptr, "DBC message " + dm.name + " " + hex(dm.id) + " not in the codec");
  }
  return diff;
}

std::string join(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

}  // namespace

TEST_CASE("the DBC and the codec tables agree in both directions", "[dbc]") {
  const dbc_file dbc = cpsdrive::test::load_dbc(CPSDRIVE_DBC_FILE);
  CHECK(dbc.messages.size() == message_count);
  std::size_t signals = 0;
  for (const auto& m : dbc.messages) signals += m.signals.size();
  CHECK(signals == signal_count);
  const auto diff = compare(dbc);
  INFO(join(diff));
  CHECK(diff.empty());
}

TEST_CASE("the DBC value tables name the codec enums", "[dbc]") {
  const dbc_file dbc = cpsdrive::test::load_dbc(CPSDRIVE_DBC_FILE);
  const auto* act = dbc.find_message(msg_id_actuation);
  REQUIRE(act != nullptr);
  const auto* source = act->find_signal("source");
  REQUIRE(source != nullptr);
  CHECK(source->values.at(static_cast<int>(actuation_source::policy)) == "POLICY");
  CHECK(source->values.at(static_cast<int>(actuation_source::safety_override)) == "SAFETY_OVERRIDE");
  CHECK(source->values.at(static_cast<int>(actuation_source::fail_safe)) == "FAIL_SAFE");
  CHECK(act->find_signal("gear_request")->values.at(static_cast<int>(gear_request_auto)) == "AUTOMATIC");
  const auto* status = dbc.find_message(msg_id_ecu_status);
  REQUIRE(status != nullptr);
  const auto& e2e_values = status->find_signal("sensor_e2e_status")->values;
  for (int v = 0; v <= 6; ++v) {
    CHECK(e2e_values.at(v) == e2e_status_name(static_cast<e2e_status>(v)));
  }
  CHECK(status->find_signal("ecu_state")->values.at(static_cast<int>(ecu_state::fail_safe)) == "FAIL_SAFE");
  const auto& faults = dbc.find_message(msg_id_fault_codes)->find_signal("last_fault")->values;
  CHECK(faults.size() == 13);
  CHECK(faults.at(static_cast<int>(fault_code::network_invalid)) == "NETWORK_INVALID");
  CHECK(faults.at(static_cast<int>(fault_code::sensor_step_mismatch)) == "SENSOR_STEP_MISMATCH");
  CHECK(faults.at(static_cast<int>(fault_code::sensor_decode_range)) == "SENSOR_DECODE_RANGE");
}

TEST_CASE("the comparison reports a changed factor a missing signal and an extra message", "[dbc]") {
  std::string text = read_text(CPSDRIVE_DBC_FILE);
  auto replace = [&text](const std::string& from, const std::string& to) {
    const auto pos = text.find(from);
    REQUIRE(pos != std::string::npos);
    text.replace(pos, from.size(), to);
  };
  replace(R"(SG_ steer : 16|12@1- (0.001,0))", R"(SG_ steer : 16|12@1- (0.002,0))");
  replace(" SG_ beam_8 : 52|10@1+ (0.2,0) [0|200] \"m\" ECU\n", "");
  replace("BA_ \"ObservationIndex\" SG_ 275 beam_8 8;\n", "");
  replace("BO_ 768 ECU_STATUS: 8 ECU",
          "BO_ 1000 EXTRA: 1 ECU\n SG_ x : 0|8@1+ (1,0) [0|255] \"\" HOST\n\nBO_ 768 ECU_STATUS: 8 ECU");
  const auto diff = compare(cpsdrive::test::parse_dbc(text));
  const std::string all = join(diff);
  INFO(all);
  CHECK(all.find("ACTUATION.steer: factor") != std::string::npos);
  CHECK(all.find("SENSOR_BEAMS_B.beam_8 missing from the DBC") != std::string::npos);
  CHECK(all.find("DBC message EXTRA 0x3e8 not in the codec") != std::string::npos);
  CHECK(diff.size() == 3);
}

TEST_CASE("the DBC reader rejects malformed lines", "[dbc]") {
  CHECK_THROWS_WITH(cpsdrive::test::parse_dbc("BO_ 256 X: 8 ECU\n SG_ a : 0|8@2+ (1,0) [0|1] \"\" HOST\n"),
                    Catch::Contains("bad SG_"));
  CHECK_THROWS_WITH(cpsdrive::test::parse_dbc(" SG_ a : 0|8@1+ (1,0) [0|1] \"\" HOST\n"),
                    Catch::Contains("outside a BO_"));
  CHECK_THROWS_WITH(cpsdrive::test::parse_dbc("BA_ \"Nope\" BO_ 1 2;\n"), Catch::Contains("unknown message"));
}
