// Tests of the SCR message codec (host/include/cpsdrive/host/scr/scr_codec.hpp, docs/scr-protocol.md).
// Expected strings were computed independently with Python: '%g' % float32(x).
#include <cstring>
#include <limits>
#include <string>
#include <string_view>

#include <catch2/catch.hpp>

#include "cpsdrive/host/scr/scr_codec.hpp"

using namespace cpsdrive::host::scr;
using namespace std::string_literals;
using namespace std::string_view_literals;

namespace {

// The `(tag ...)` group of an encoded state message.
std::string group(const std::string& msg, const std::string& tag) {
  const auto open = msg.find("(" + tag + " ");
  REQUIRE(open != std::string::npos);
  const auto close = msg.find(')', open);
  REQUIRE(close != std::string::npos);
  return msg.substr(open, close - open + 1);
}

std::string angle_text(double v) {
  scr_sensors s;
  s.angle_rad = v;
  return group(encode_sensors(s), "angle");
}

scr_sensors hand_built_sensors() {
  scr_sensors s;
  s.angle_rad = 0.0123;
  s.cur_lap_time_s = 1.2;
  s.damage = 0.0;
  s.dist_from_start_m = 1234.5678;
  s.dist_raced_m = 56.25;
  s.fuel_l = 94.0;
  s.gear = 3;
  s.last_lap_time_s = 0.0;
  s.opponents_m[0] = 12.5;
  s.opponents_m[17] = 5.0;
  s.opponents_m[35] = 199.9999;
  s.race_pos = 2;
  s.rpm = 4321.5;
  s.speed_x_kmh = 123.456789;
  s.speed_y_kmh = -0.5;
  s.speed_z_kmh = 1e-5;
  for (std::size_t i = 0; i < s.track_m.size(); ++i) s.track_m[i] = static_cast<double>(i) + 0.25;
  s.track_pos = -1.0 / 3.0;
  s.wheel_spin_vel_radps = {123456789.0, -0.0, 0.1, 98.7654321};
  s.z_m = 0.345;
  return s;
}

const std::string hand_built_text =
    "(angle 0.0123)(curLapTime 1.2)(damage 0)(distFromStart 1234.57)(distRaced 56.25)(fuel 94)"
    "(gear 3)(lastLapTime 0)(opponents 12.5 200 200 200 200 200 200 200 200 200 200 200 200 200 "
    "200 200 200 5 200 200 200 200 200 200 200 200 200 200 200 200 200 200 200 200 200 200)"
    "(racePos 2)(rpm 4321.5)(speedX 123.457)(speedY -0.5)(speedZ 1e-05)(track 0.25 1.25 2.25 3.25 "
    "4.25 5.25 6.25 7.25 8.25 9.25 10.25 11.25 12.25 13.25 14.25 15.25 16.25 17.25 18.25)"
    "(trackPos -0.333333)(wheelSpinVel 1.23457e+08 -0 0.1 98.7654)(z 0.345)(focus -1 -1 -1 -1 -1)";

scr_sensors all_fields(double v, int ints) {
  scr_sensors s;
  s.angle_rad = s.cur_lap_time_s = s.damage = s.dist_from_start_m = s.dist_raced_m = s.fuel_l = v;
  s.last_lap_time_s = s.rpm = s.speed_x_kmh = s.speed_y_kmh = s.speed_z_kmh = s.track_pos = s.z_m = v;
  s.opponents_m.fill(v);
  s.track_m.fill(v);
  s.wheel_spin_vel_radps.fill(v);
  s.focus_m.fill(v);
  s.gear = s.race_pos = ints;
  return s;
}

}  // namespace

// --- State message -------------------------------------------------------------------------------

TEST_CASE("a hand-built sensor set encodes to exactly scr_server's text", "[scr][encode]") {
  char buf[max_message_bytes];
  std::memset(buf, 'x', sizeof buf);
  const std::size_t n = encode_sensors(hand_built_sensors(), buf, sizeof buf);
  CHECK(n == hand_built_text.size());
  CHECK(std::string(buf, n) == hand_built_text);
  CHECK(buf[n] == '\0');
  CHECK(encode_sensors(hand_built_sensors()) == hand_built_text);
}

TEST_CASE("default sensors are a car at rest with nothing around and no readings", "[scr][encode]") {
  const std::string msg = encode_sensors(scr_sensors{});
  CHECK(group(msg, "angle") == "(angle 0)");
  CHECK(group(msg, "gear") == "(gear 0)");
  CHECK(group(msg, "racePos") == "(racePos 1)");
  CHECK(group(msg, "track") == "(track -1 -1 -1 -1 -1 -1 -1 -1 -1 -1 -1 -1 -1 -1 -1 -1 -1 -1 -1)");
  CHECK(group(msg, "wheelSpinVel") == "(wheelSpinVel 0 0 0 0)");
  CHECK(group(msg, "focus") == "(focus -1 -1 -1 -1 -1)");
  std::string opponents = "(opponents";
  for (int k = 0; k < 36; ++k) opponents += " 200";
  CHECK(group(msg, "opponents") == opponents + ")");
}

TEST_CASE("numbers are printed like %g of the value rounded to float", "[scr][encode]") {
  CHECK(angle_text(0.0) == "(angle 0)");
  CHECK(angle_text(-0.5) == "(angle -0.5)");
  CHECK(angle_text(1e-5) == "(angle 1e-05)");
  CHECK(angle_text(123456789.0) == "(angle 1.23457e+08)");
  CHECK(angle_text(1e6) == "(angle 1e+06)");
  CHECK(angle_text(100000.0) == "(angle 100000)");
  CHECK(angle_text(0.0001) == "(angle 0.0001)");
  CHECK(angle_text(0.0001234567) == "(angle 0.000123457)");
  CHECK(angle_text(-3.14159265) == "(angle -3.14159)");
  CHECK(angle_text(-0.0) == "(angle -0)");
  CHECK(angle_text(0.1) == "(angle 0.1)");  // float 0.1 is 0.100000001...: 6 digits hide it
  CHECK(angle_text(1e300) == "(angle inf)");
  CHECK(angle_text(-std::numeric_limits<double>::infinity()) == "(angle -inf)");
}

TEST_CASE("integer fields are printed without a decimal point", "[scr][encode]") {
  scr_sensors s;
  s.gear = -1;
  s.race_pos = 12;
  const std::string msg = encode_sensors(s);
  CHECK(group(msg, "gear") == "(gear -1)");
  CHECK(group(msg, "racePos") == "(racePos 12)");
}

TEST_CASE("fields go out in scr_server's order with no separators", "[scr][encode]") {
  const std::string msg = encode_sensors(hand_built_sensors());
  const char* order[] = {"angle",    "curLapTime",   "damage",      "distFromStart", "distRaced",
                         "fuel",     "gear",         "lastLapTime", "opponents",     "racePos",
                         "rpm",      "speedX",       "speedY",      "speedZ",        "track",
                         "trackPos", "wheelSpinVel", "z",           "focus"};
  std::size_t at = 0;
  for (const char* tag : order) {
    INFO(tag);
    REQUIRE(msg.compare(at, std::strlen(tag) + 1, "("s + tag) == 0);
    at = msg.find(')', at) + 1;
  }
  CHECK(at == msg.size());
}

TEST_CASE("extreme physical values stay under 1000 bytes at full precision", "[scr][encode]") {
  scr_sensors s = all_fields(-123.4567, -1);
  s.angle_rad = -3.14159265;
  s.cur_lap_time_s = s.last_lap_time_s = s.dist_from_start_m = 12345.678;
  s.dist_raced_m = -123456.7;
  s.damage = 10000.0;
  s.fuel_l = 94.99999;  // "95"
  s.rpm = 10471.97;
  s.opponents_m.fill(199.9991);
  s.track_m.fill(199.9991);
  s.focus_m.fill(199.9991);
  s.track_pos = -12.345678;
  s.z_m = -0.1234567;
  s.race_pos = 10;
  char buf[max_message_bytes];
  const std::size_t n = encode_sensors(s, buf, sizeof buf);
  CHECK(n == 792);  // Python: len of the same message at %g
  CHECK(n + 1 < max_message_bytes);
  CHECK(group(std::string(buf, n), "track").find("(track 199.999 199.999 ") == 0);
}

TEST_CASE("pathological values fall back to fewer digits instead of overflowing 1000 bytes",
          "[scr][encode]") {
  // Every number 12 characters at %g: 1193 bytes at 6 digits, 962 at 3 (Python).
  const int min_int = std::numeric_limits<int>::min();
  const scr_sensors s = all_fields(-1.234567e-05, min_int);
  char buf[max_message_bytes];
  const std::size_t n = encode_sensors(s, buf, sizeof buf);
  CHECK(n == 962);
  CHECK(buf[n] == '\0');
  const std::string msg(buf, n);
  CHECK(group(msg, "angle") == "(angle -1.23e-05)");
  CHECK(group(msg, "gear") == "(gear -2147483648)");
  // With a large enough buffer the full precision is kept.
  char big[2000];
  CHECK(encode_sensors(s, big, sizeof big) == 1193);
  CHECK(std::string_view(big).substr(0, 19) == "(angle -1.23457e-05");
}

TEST_CASE("non-finite sensor values encode as nan/inf and fit", "[scr][encode]") {
  const scr_sensors s = all_fields(std::numeric_limits<double>::quiet_NaN(), 0);
  const std::string msg = encode_sensors(s);
  CHECK(group(msg, "angle") == "(angle nan)");
  CHECK(msg.size() < max_message_bytes);
}

TEST_CASE("a buffer too small gives fewer digits, then 0 and an empty string, never an overrun",
          "[scr][encode]") {
  char buf[64];
  std::memset(buf, 'x', sizeof buf);
  CHECK(encode_sensors(hand_built_sensors(), buf, 32) == 0);
  CHECK(buf[0] == '\0');
  CHECK(buf[32] == 'x');
  CHECK(encode_sensors(hand_built_sensors(), buf, 0) == 0);
  CHECK(encode_sensors(hand_built_sensors(), nullptr, 100) == 0);
  // Exactly the text plus its NUL fits; one byte less does not.
  std::string exact(hand_built_text.size() + 1, 'x');
  CHECK(encode_sensors(hand_built_sensors(), exact.data(), exact.size()) == hand_built_text.size());
  // One byte less: the message is reprinted with 5 significant digits.
  const std::size_t n5 = encode_sensors(hand_built_sensors(), exact.data(), exact.size() - 1);
  CHECK(n5 == 530);
  const std::string msg5(exact.data(), n5);
  CHECK(group(msg5, "distFromStart") == "(distFromStart 1234.6)");
  CHECK(group(msg5, "speedX") == "(speedX 123.46)");
  CHECK(group(msg5, "wheelSpinVel") == "(wheelSpinVel 1.2346e+08 -0 0.1 98.765)");
}

// --- Control message -----------------------------------------------------------------------------

TEST_CASE("a full control message from snakeoil is read field by field", "[scr][controls]") {
  // snakeoil3_gym writes every value with %.3f and focus as a list.
  const auto c = parse_controls(
      "(accel 0.200)(brake 0.000)(clutch 0.000)(gear 3.000)(steer -0.250)(focus -90 -45 0 45 90)"
      "(meta 0.000)");
  CHECK(c.valid);
  CHECK(c.accel == 0.2);
  CHECK(c.brake == 0.0);
  CHECK(c.clutch == 0.0);
  CHECK(c.gear == 3);
  CHECK(c.steer == -0.25);
  CHECK(c.focus_deg == -90);
  CHECK(c.meta == 0);
}

TEST_CASE("control fields are accepted in any order and with whitespace", "[scr][controls]") {
  const auto c = parse_controls(" (meta 1) (steer\t1) (gear -1)(clutch 0.5)  (brake .75)(accel 1e-1)");
  CHECK(c.valid);
  CHECK(c.meta == 1);
  CHECK(c.steer == 1.0);
  CHECK(c.gear == -1);
  CHECK(c.clutch == 0.5);
  CHECK(c.brake == 0.75);
  CHECK(c.accel == 0.1);
}

TEST_CASE("missing control fields take scr_server's defaults, gear 1", "[scr][controls]") {
  const auto c = parse_controls("(steer 0.5)");
  CHECK(c.valid);
  CHECK(c.steer == 0.5);
  CHECK(c.accel == 0.0);
  CHECK(c.brake == 0.0);
  CHECK(c.gear == 1);
  CHECK(c.clutch == 0.0);
  CHECK(c.focus_deg == 0);
  CHECK(c.meta == 0);
}

TEST_CASE("integer fields read their integer prefix like istream >> int", "[scr][controls]") {
  CHECK(parse_controls("(gear 3.000)").gear == 3);
  CHECK(parse_controls("(gear -1.000)").gear == -1);
  CHECK(parse_controls("(gear +2)").gear == 2);
  CHECK(parse_controls("(gear 4.9)").gear == 4);
  CHECK(parse_controls("(meta 1.000)").meta == 1);
  CHECK(parse_controls("(focus 45.000)").focus_deg == 45);
}

TEST_CASE("control values are clamped to their ranges", "[scr][controls]") {
  const auto c = parse_controls("(accel 1.5)(brake -2)(gear 9)(steer -7)(clutch 1e9)(meta 5)");
  CHECK(c.accel == 1.0);
  CHECK(c.brake == 0.0);
  CHECK(c.gear == 6);
  CHECK(c.steer == -1.0);
  CHECK(c.clutch == 1.0);
  CHECK(c.meta == 0);  // only 1 restarts
  CHECK(parse_controls("(gear -3)").gear == -1);
  CHECK(parse_controls("(gear 99999999999999999999)").gear == 6);
  CHECK(parse_controls("(gear -99999999999999999999)").gear == -1);
}

TEST_CASE("a focus outside -90..90 means no focus request", "[scr][controls]") {
  CHECK(parse_controls("(focus 90)").focus_deg == 90);
  CHECK(parse_controls("(focus -90)").focus_deg == -90);
  CHECK(parse_controls("(focus 91)").focus_deg == no_focus_request_deg);
  CHECK(parse_controls("(focus -360)").focus_deg == no_focus_request_deg);
}

TEST_CASE("unknown control fields are ignored and the first group of a tag wins", "[scr][controls]") {
  const auto c = parse_controls("(horn 1)(accel 0.5)(accel 0.9)(Accel 0.1)(steering 1)");
  CHECK(c.valid);
  CHECK(c.accel == 0.5);
  CHECK(c.steer == 0.0);
  const auto unreadable_first = parse_controls("(accel abc)(accel 0.9)");
  CHECK_FALSE(unreadable_first.valid);
  CHECK(unreadable_first.accel == 0.0);
  CHECK_FALSE(parse_controls("(horn 1)(lights 2)").valid);
}

TEST_CASE("garbage, empty and truncated control messages give defaults and no valid flag",
          "[scr][controls]") {
  for (const std::string_view text :
       {""sv, "garbage"sv, "((((("sv, ")))"sv, "(accel 0."sv, "(accel"sv, "(accel )"sv, "(accel nan)"sv,
        "(accel inf)"sv, "(accel +-1)"sv, "(gear .5)"sv, "(gear -)"sv, "()"sv, "(  )"sv, "\xff\xfe("sv}) {
    INFO(std::string(text));
    const auto c = parse_controls(text);
    CHECK_FALSE(c.valid);
    CHECK(c.accel == 0.0);
    CHECK(c.gear == 1);
    CHECK(c.steer == 0.0);
  }
  // A complete group before the truncated one still counts.
  const auto c = parse_controls("(steer 0.5)(accel 0.");
  CHECK(c.valid);
  CHECK(c.steer == 0.5);
  CHECK(c.accel == 0.0);
}

TEST_CASE("the control text ends at the first NUL, like scr_server's C string", "[scr][controls]") {
  const std::string with_nul = "(accel 1)\0(brake 1)"s;
  REQUIRE(with_nul.size() == 19);
  const auto c = parse_controls(with_nul);
  CHECK(c.valid);
  CHECK(c.accel == 1.0);
  CHECK(c.brake == 0.0);
  CHECK_FALSE(parse_controls("\0(accel 1)"s).valid);
}

TEST_CASE("control parsing never reads past the view", "[scr][controls]") {
  // The view stops in the middle of a number and of a group; the bytes after it must not count.
  const std::string text = "(steer 0.5)(accel 0.25)";
  CHECK(parse_controls(std::string_view(text).substr(0, 10)).valid == false);  // "(steer 0.5"
  const auto c = parse_controls(std::string_view(text).substr(0, 11));
  CHECK(c.steer == 0.5);
  CHECK(c.accel == 0.0);
  // A number at the very end of the view: "(gear 3" + ")" outside.
  const std::string g = "(gear 3)";
  CHECK(parse_controls(std::string_view(g).substr(0, 7)).gear == 1);
}

// --- Init message --------------------------------------------------------------------------------

TEST_CASE("an SCR datagram without init angles gets -90..90 step 10", "[scr][init]") {
  const auto i = parse_init("SCR");
  CHECK(i.accepted);
  CHECK_FALSE(i.custom_angles);
  CHECK(i.angles_deg[0] == -90.0);
  CHECK(i.angles_deg[9] == 0.0);
  CHECK(i.angles_deg[18] == 90.0);
  for (std::size_t k = 0; k < i.angles_deg.size(); ++k)
    CHECK(i.angles_deg[k] == -90.0 + 10.0 * static_cast<double>(k));
}

TEST_CASE("snakeoil's init with .5 and -.5 angles is read", "[scr][init]") {
  const auto i = parse_init("SCR(init -45 -19 -12 -7 -4 -2.5 -1.7 -1 -.5 0 .5 1 1.7 2.5 4 7 12 19 45)");
  CHECK(i.accepted);
  CHECK(i.custom_angles);
  CHECK(i.angles_deg[0] == -45.0);
  CHECK(i.angles_deg[5] == -2.5);
  CHECK(i.angles_deg[8] == -0.5);
  CHECK(i.angles_deg[9] == 0.0);
  CHECK(i.angles_deg[10] == 0.5);
  CHECK(i.angles_deg[18] == 45.0);
}

TEST_CASE("init angles accept exponents, a sign and an id after SCR", "[scr][init]") {
  const auto i =
      parse_init("SCR-VIS(init -9e1 -7.5E1 -60 -45 -30 -20 -15 -10 -5 0 +5 10 15 20 30 45 60 75 9e+1)");
  CHECK(i.accepted);
  CHECK(i.custom_angles);
  CHECK(i.angles_deg[0] == -90.0);
  CHECK(i.angles_deg[1] == -75.0);
  CHECK(i.angles_deg[10] == 5.0);
  CHECK(i.angles_deg[18] == 90.0);
}

TEST_CASE("fewer than 19 init angles fall back to all defaults", "[scr][init]") {
  const auto i = parse_init("SCR(init -45 0 45)");
  CHECK(i.accepted);
  CHECK_FALSE(i.custom_angles);
  CHECK(i.angles_deg == scr_init::default_angles());
  const auto bad = parse_init("SCR(init 1 2 3 4 5 6 7 8 9 x 11 12 13 14 15 16 17 18 19)");
  CHECK_FALSE(bad.custom_angles);
  CHECK(bad.angles_deg == scr_init::default_angles());
  CHECK_FALSE(parse_init("SCR(init 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19").custom_angles);
}

TEST_CASE("more than 19 init angles: the first 19 are used", "[scr][init]") {
  const auto i = parse_init("SCR(init 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21)");
  CHECK(i.custom_angles);
  CHECK(i.angles_deg[0] == 1.0);
  CHECK(i.angles_deg[18] == 19.0);
}

TEST_CASE("a datagram not starting with SCR is not an identification", "[scr][init]") {
  for (const std::string_view text :
       {""sv, "SC"sv, "scr(init 0)"sv, "(init -90 -80)"sv, "championship2010 1 SCR(init 0)"sv, " SCR"sv}) {
    INFO(std::string(text));
    const auto i = parse_init(text);
    CHECK_FALSE(i.accepted);
    CHECK_FALSE(i.custom_angles);
    CHECK(i.angles_deg == scr_init::default_angles());
  }
  CHECK_FALSE(parse_init("\0SCR"s).accepted);
  CHECK(parse_init("SCR\0garbage"s).accepted);
}

TEST_CASE("protocol constants match scr_server", "[scr]") {
  CHECK(identified_reply == "***identified***");
  CHECK(restart_msg == "***restart***");
  CHECK(shutdown_msg == "***shutdown***");
  CHECK(default_port == 3001);
  CHECK(answer_timeout.count() == 10);
  CHECK(control_period.count() == 20);
}
