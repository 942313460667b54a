// CAN bit-time arithmetic: the formulas, CRC-15 against its check value and an independent long
// division, stuff-bit counting against hand-worked frames and a brute-force stuffer, and the bus load
// figures quoted in docs/can-messages.md.
#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

#include "cpsdrive/fw/can_bits.h"
#include "cpsdrive/fw/can_messages.h"

using namespace cpsdrive::fw;

namespace {

std::uint16_t reference_crc15(std::vector<int> bits) {
  const int poly[16] = {1, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1};  // x^15 + 0x4599
  const std::size_t n = bits.size();
  for (int k = 0; k < 15; ++k) bits.push_back(0);
  for (std::size_t i = 0; i < n; ++i) {
    if (bits[i] != 0) {
      for (int k = 0; k < 16; ++k) bits[i + static_cast<std::size_t>(k)] ^= poly[k];
    }
  }
  std::uint16_t crc = 0;
  for (std::size_t i = n; i < n + 15; ++i) crc = static_cast<std::uint16_t>((crc << 1) | bits[i]);
  return crc;
}

// Brute force: actually insert the stuff bits, as a transmitter does.
std::vector<int> stuff(const std::vector<int>& in) {
  std::vector<int> out;
  int run = 0;
  int last = -1;
  for (int b : in) {
    out.push_back(b);
    run = (b == last) ? run + 1 : 1;
    last = b;
    if (run == 5) {
      out.push_back(1 - b);
      last = 1 - b;
      run = 1;
    }
  }
  return out;
}

std::vector<int> frame_bits(const can_frame& f) {
  std::vector<int> bits;
  bits.push_back(0);
  for (int b = 10; b >= 0; --b) bits.push_back(static_cast<int>((f.id >> b) & 1u));
  bits.push_back(0);
  bits.push_back(0);
  bits.push_back(0);
  for (int b = 3; b >= 0; --b) bits.push_back((f.dlc >> b) & 1);
  for (int i = 0; i < f.dlc; ++i) {
    for (int b = 7; b >= 0; --b) bits.push_back((f.data[i] >> b) & 1);
  }
  const std::uint16_t crc = reference_crc15(bits);
  for (int b = 14; b >= 0; --b) bits.push_back((crc >> b) & 1);
  return bits;
}

constexpr can_frame make(std::uint32_t id, std::uint8_t dlc, std::uint8_t d0 = 0, std::uint8_t d1 = 0) {
  can_frame f{};
  f.id = id;
  f.dlc = dlc;
  f.data[0] = d0;
  f.data[1] = d1;
  return f;
}

}  // namespace

TEST_CASE("nominal and worst case frame lengths", "[bits]") {
  STATIC_REQUIRE(can_frame_bits_nominal(8) == 111);
  STATIC_REQUIRE(can_frame_bits_worst(8) == 135);
  STATIC_REQUIRE(can_frame_bits_nominal(0) == 47);
  STATIC_REQUIRE(can_frame_bits_worst(0) == 55);
  STATIC_REQUIRE(can_frame_bits_nominal(4) == 79);
  STATIC_REQUIRE(can_frame_bits_worst(4) == 95);
  CHECK(can_bits_to_us(111, 500000) == Approx(222.0));
  CHECK(can_bits_to_us(135, 500000) == Approx(270.0));
}

TEST_CASE("crc15 check value and independent long division", "[bits]") {
  const std::uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  CHECK(can_crc15_bytes(check, sizeof(check)) == 0x059E);
  std::uint32_t state = 99;
  for (int n = 0; n < 100; ++n) {
    std::vector<int> bits(static_cast<std::size_t>(19 + n));
    std::vector<std::uint8_t> raw(bits.size());
    for (std::size_t i = 0; i < bits.size(); ++i) {
      state = state * 1103515245u + 12345u;
      bits[i] = static_cast<int>((state >> 16) & 1u);
      raw[i] = static_cast<std::uint8_t>(bits[i]);
    }
    CHECK(can_crc15_bits(raw.data(), raw.size()) == reference_crc15(bits));
  }
}

TEST_CASE("hand-worked frame: id 0 dlc 0 all dominant", "[bits]") {
  // 34 zeros (the CRC of zeros is 0): a stuff bit after zeros 5, 10, 15, 20, 25, 30 -> 6.
  constexpr can_frame_bit_count r = can_frame_bits_exact(make(0x000, 0));
  STATIC_REQUIRE(r.crc15 == 0);
  STATIC_REQUIRE(r.stuffed_region_bits == 34);
  STATIC_REQUIRE(r.stuff_bits == 6);
  STATIC_REQUIRE(r.total_bits == 53);
}

TEST_CASE("hand-worked frame: id 0 dlc 8 data zero", "[bits]") {
  // 15 zeros (SOF, id, RTR, IDE, r0): stuff after zeros 5, 10, 15 -> 3. DLC 1000: the 1 follows the
  // stuffed 1; then 3 + 64 = 67 zeros: floor(67 / 5) = 13 stuff bits, 2 zeros left in the run. CRC
  // 0x145B = 001010001011011 adds 2 zeros (run 4) and no run of 5 -> 16 stuff bits, 98 + 16 + 13 = 127.
  constexpr can_frame_bit_count r = can_frame_bits_exact(make(0x000, 8));
  STATIC_REQUIRE(r.crc15 == 0x145B);
  STATIC_REQUIRE(r.stuff_bits == 16);
  STATIC_REQUIRE(r.total_bits == 127);
}

TEST_CASE("hand-worked frame: id 0x7FF dlc 0", "[bits]") {
  // 0 11111|0 11111|0 1 000 00|1 00 010011100101111 (CRC 0x272F): stuff bits after ones 5 and 10
  // and after the fifth zero of RTR IDE r0 DLC -> 3; 34 + 3 + 13 = 50.
  constexpr can_frame_bit_count r = can_frame_bits_exact(make(0x7FF, 0));
  STATIC_REQUIRE(r.crc15 == 0x272F);
  STATIC_REQUIRE(r.stuff_bits == 3);
  STATIC_REQUIRE(r.total_bits == 50);
}

TEST_CASE("hand-worked frame: id 0x123 dlc 2 data AB CD", "[bits]") {
  // 0 00100100011 000 00|1 10 10101011 11001101 1111|0 11100111100 (CRC 0x7F3C): one stuff bit in
  // r0/DLC, one in the CRC after the data's trailing 1 and four CRC ones -> 2; 50 + 2 + 13 = 65.
  constexpr can_frame_bit_count r = can_frame_bits_exact(make(0x123, 2, 0xAB, 0xCD));
  STATIC_REQUIRE(r.crc15 == 0x7F3C);
  STATIC_REQUIRE(r.stuff_bits == 2);
  STATIC_REQUIRE(r.total_bits == 65);
}

TEST_CASE("exact count matches a brute-force stuffer and stays within the bounds", "[bits]") {
  std::uint32_t state = 7;
  for (int n = 0; n < 2000; ++n) {
    can_frame f{};
    state = state * 1664525u + 1013904223u;
    f.id = (state >> 8) & 0x7FFu;
    f.dlc = static_cast<std::uint8_t>((state >> 4) % 9u);
    for (auto& byte : f.data) {
      state = state * 1664525u + 1013904223u;
      // Bias towards long runs (0x00 / 0xFF) so that heavy stuffing is exercised too.
      byte = (state >> 30) == 0 ? 0x00 : (state >> 30) == 1 ? 0xFF : static_cast<std::uint8_t>(state >> 12);
    }
    const can_frame_bit_count r = can_frame_bits_exact(f);
    const std::vector<int> plain = frame_bits(f);
    const std::vector<int> stuffed = stuff(plain);
    INFO("frame " << n << " id " << f.id << " dlc " << int(f.dlc));
    CHECK(r.stuffed_region_bits == plain.size());
    CHECK(r.stuff_bits == stuffed.size() - plain.size());
    CHECK(r.total_bits >= can_frame_bits_nominal(f.dlc));
    CHECK(r.total_bits <= can_frame_bits_worst(f.dlc));
    // No six equal bits in a row on the wire.
    int run = 0;
    for (std::size_t i = 0; i < stuffed.size(); ++i) {
      run = (i > 0 && stuffed[i] == stuffed[i - 1]) ? run + 1 : 1;
      CHECK(run <= 5);
    }
  }
}

namespace {
constexpr uint32_t step_bits(bool worst) {
  uint32_t bits = 0;
  for (const message_desc& m : message_table) {
    if (m.cycle_ms == 20) bits += worst ? can_frame_bits_worst(m.dlc) : can_frame_bits_nominal(m.dlc);
  }
  return bits;
}
constexpr uint32_t slow_bits_per_100ms(bool worst) {
  uint32_t bits = 0;
  for (const message_desc& m : message_table) {
    if (m.cycle_ms == 100) bits += worst ? can_frame_bits_worst(m.dlc) : can_frame_bits_nominal(m.dlc);
  }
  return bits;
}
}  // namespace

TEST_CASE("bus load figures of docs/can-messages.md", "[bits]") {
  // One 20 ms control step: 5 SENSOR_* + ACTUATION, all 8 bytes. 500 kbit/s -> 10000 bits per step.
  STATIC_REQUIRE(step_bits(false) == 666);
  STATIC_REQUIRE(step_bits(true) == 810);
  // The 100 ms frames: ECU_STATUS, FAULT_CODES (8 bytes), two heartbeats (4 bytes).
  STATIC_REQUIRE(slow_bits_per_100ms(false) == 2 * 111 + 2 * 79);
  STATIC_REQUIRE(slow_bits_per_100ms(true) == 2 * 135 + 2 * 95);
  CHECK(100.0 * step_bits(false) / 10000.0 == Approx(6.66));
  CHECK(100.0 * step_bits(true) / 10000.0 == Approx(8.10));
  CHECK(100.0 * (5 * step_bits(false) + slow_bits_per_100ms(false)) / 50000.0 == Approx(7.42));
  CHECK(100.0 * (5 * step_bits(true) + slow_bits_per_100ms(true)) / 50000.0 == Approx(9.02));
}
