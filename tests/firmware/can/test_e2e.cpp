// E2E protection: the two CRC-8 variants against published check values and an independent bitwise
// reference, protect(), and the Profile 1 style receiver through every transition.
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <vector>

#include "cpsdrive/fw/e2e.h"

using namespace cpsdrive::fw;

namespace {

// Independent reference: the polynomial division written out on a bit string (MSB first), not the
// shift-register form the firmware uses.
std::uint8_t reference_crc8(const std::vector<std::uint8_t>& bytes, std::uint8_t init, std::uint8_t xor_out) {
  std::vector<int> bits;
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    std::uint8_t b = bytes[i];
    if (i == 0) b = static_cast<std::uint8_t>(b ^ init);  // init is equivalent to xoring the first byte
    for (int k = 7; k >= 0; --k) bits.push_back((b >> k) & 1);
  }
  for (int k = 0; k < 8; ++k) bits.push_back(0);    // multiply by x^8
  const int poly[9] = {1, 0, 0, 0, 1, 1, 1, 0, 1};  // x^8 + x^4 + x^3 + x^2 + 1 = 0x11D
  for (std::size_t i = 0; i + 8 < bits.size(); ++i) {
    if (bits[i] != 0) {
      for (int k = 0; k < 9; ++k) bits[i + static_cast<std::size_t>(k)] ^= poly[k];
    }
  }
  std::uint8_t crc = 0;
  for (std::size_t i = bits.size() - 8; i < bits.size(); ++i) {
    crc = static_cast<std::uint8_t>((crc << 1) | bits[i]);
  }
  return static_cast<std::uint8_t>(crc ^ xor_out);
}

const std::uint8_t check_string[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};

can_frame make_frame(std::uint8_t fill) {
  can_frame f{};
  f.id = 0x110;
  f.dlc = 8;
  for (std::uint8_t i = 0; i < 8; ++i) f.data[i] = static_cast<std::uint8_t>(fill + 17 * i);
  return f;
}

constexpr std::uint16_t test_data_id = 0x4110;

can_frame protected_frame(std::uint8_t counter, std::uint8_t fill = 0x21) {
  can_frame f = make_frame(fill);
  REQUIRE(e2e_protect(&f, test_data_id, counter));
  return f;
}

}  // namespace

TEST_CASE("crc8 sae j1850 check value is 0x4B", "[e2e]") {
  CHECK(crc8_sae_j1850(check_string, sizeof(check_string)) == 0x4B);
  CHECK(crc8_sae_j1850(nullptr, 0) == 0x00);  // init 0xFF xor 0xFF on no data
}

TEST_CASE("crc8 profile 1 check value is 0x37", "[e2e]") {
  CHECK(crc8_profile1(check_string, sizeof(check_string), 0x00) == 0x37);
}

TEST_CASE("AUTOSAR CRC library example vectors for SAE J1850", "[e2e]") {
  // AUTOSAR SWS CRC Library, Crc_CalculateCRC8 examples.
  const std::uint8_t v1[] = {0x00, 0x00, 0x00, 0x00};
  const std::uint8_t v2[] = {0xF2, 0x01, 0x83};
  const std::uint8_t v3[] = {0x0F, 0xAA, 0x00, 0x55};
  const std::uint8_t v4[] = {0x00, 0xFF, 0x55, 0x11};
  const std::uint8_t v5[] = {0x33, 0x22, 0x55, 0xAA, 0xBB, 0xCC, 0xDD, 0xEE, 0xFF};
  const std::uint8_t v6[] = {0x92, 0x6B, 0x55};
  const std::uint8_t v7[] = {0xFF, 0xFF, 0xFF, 0xFF};
  CHECK(crc8_sae_j1850(v1, sizeof(v1)) == 0x59);
  CHECK(crc8_sae_j1850(v2, sizeof(v2)) == 0x37);
  CHECK(crc8_sae_j1850(v3, sizeof(v3)) == 0x79);
  CHECK(crc8_sae_j1850(v4, sizeof(v4)) == 0xB8);
  CHECK(crc8_sae_j1850(v5, sizeof(v5)) == 0xCB);
  CHECK(crc8_sae_j1850(v6, sizeof(v6)) == 0x8C);
  CHECK(crc8_sae_j1850(v7, sizeof(v7)) == 0x74);
}

TEST_CASE("both crc8 variants match an independent polynomial division", "[e2e]") {
  std::uint32_t state = 12345;
  for (int n = 0; n < 200; ++n) {
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(1 + n % 12));
    for (auto& b : bytes) {
      state = state * 1664525u + 1013904223u;
      b = static_cast<std::uint8_t>(state >> 24);
    }
    INFO("vector " << n);
    CHECK(crc8_sae_j1850(bytes.data(), bytes.size()) == reference_crc8(bytes, 0xFF, 0xFF));
    CHECK(crc8_profile1(bytes.data(), bytes.size(), 0x00) == reference_crc8(bytes, 0x00, 0x00));
  }
  CHECK(reference_crc8({'1', '2', '3', '4', '5', '6', '7', '8', '9'}, 0xFF, 0xFF) == 0x4B);
  CHECK(reference_crc8({'1', '2', '3', '4', '5', '6', '7', '8', '9'}, 0x00, 0x00) == 0x37);
}

TEST_CASE("frame crc covers DataID low, DataID high and bytes 1 to 7", "[e2e]") {
  const can_frame f = make_frame(0x30);
  std::vector<std::uint8_t> input = {0x10, 0x41};
  for (int i = 1; i < 8; ++i) input.push_back(f.data[i]);
  CHECK(e2e_frame_crc(f, 0x4110) == reference_crc8(input, 0x00, 0x00));
  // Swapping the DataID bytes changes the CRC: both bytes and their order are covered.
  CHECK(e2e_frame_crc(f, 0x4110) != e2e_frame_crc(f, 0x1041));
  // Byte 0 (the CRC's own place) is not covered.
  can_frame g = f;
  g.data[0] = static_cast<std::uint8_t>(g.data[0] ^ 0xFF);
  CHECK(e2e_frame_crc(f, 0x4110) == e2e_frame_crc(g, 0x4110));
}

TEST_CASE("protect writes the counter nibble and the crc and keeps the high nibble", "[e2e]") {
  can_frame f = make_frame(0x5A);
  const std::uint8_t high = static_cast<std::uint8_t>(f.data[1] & 0xF0);
  REQUIRE(e2e_protect(&f, test_data_id, 9));
  CHECK((f.data[1] & 0x0F) == 9);
  CHECK((f.data[1] & 0xF0) == high);
  CHECK(e2e_counter_of(f) == 9);
  CHECK(f.data[0] == e2e_frame_crc(f, test_data_id));
}

TEST_CASE("protect rejects counter 15 and bad lengths and leaves the frame untouched", "[e2e]") {
  can_frame f = make_frame(0x11);
  const can_frame before = f;
  CHECK_FALSE(e2e_protect(&f, test_data_id, 15));
  CHECK(std::memcmp(&f, &before, sizeof(f)) == 0);
  f.dlc = 1;
  CHECK_FALSE(e2e_protect(&f, test_data_id, 3));
  f.dlc = 9;
  CHECK_FALSE(e2e_protect(&f, test_data_id, 3));
  CHECK_FALSE(e2e_protect(nullptr, test_data_id, 3));
}

TEST_CASE("sender counter wraps from 14 to 0", "[e2e]") {
  CHECK(e2e_next_counter(0) == 1);
  CHECK(e2e_next_counter(13) == 14);
  CHECK(e2e_next_counter(14) == 0);
}

TEST_CASE("receiver: first frame is INITIAL, then 0 1 2 are OK", "[e2e]") {
  e2e_receiver rx{};
  e2e_receiver_init(&rx, test_data_id, 2);
  CHECK(e2e_receiver_check(&rx, protected_frame(0)) == e2e_status::initial);
  CHECK(e2e_receiver_check(&rx, protected_frame(1)) == e2e_status::ok);
  CHECK(e2e_receiver_check(&rx, protected_frame(2)) == e2e_status::ok);
  CHECK(rx.last_counter == 2);
}

TEST_CASE("receiver: first frame may have any counter", "[e2e]") {
  e2e_receiver rx{};
  e2e_receiver_init(&rx, test_data_id, 2);
  CHECK(e2e_receiver_check(&rx, protected_frame(11)) == e2e_status::initial);
  CHECK(e2e_receiver_check(&rx, protected_frame(12)) == e2e_status::ok);
}

TEST_CASE("receiver: repeated counter is REPEATED and does not move the reference", "[e2e]") {
  e2e_receiver rx{};
  e2e_receiver_init(&rx, test_data_id, 2);
  e2e_receiver_check(&rx, protected_frame(4));
  CHECK(e2e_receiver_check(&rx, protected_frame(5)) == e2e_status::ok);
  CHECK(e2e_receiver_check(&rx, protected_frame(5)) == e2e_status::repeated);
  CHECK(e2e_receiver_check(&rx, protected_frame(5, 0x77)) == e2e_status::repeated);
  CHECK(e2e_receiver_check(&rx, protected_frame(6)) == e2e_status::ok);
}

TEST_CASE("receiver: skipping within max delta is OK_SOME_LOST", "[e2e]") {
  e2e_receiver rx{};
  e2e_receiver_init(&rx, test_data_id, 3);
  e2e_receiver_check(&rx, protected_frame(0));
  CHECK(e2e_receiver_check(&rx, protected_frame(2)) == e2e_status::ok_some_lost);  // 1 lost
  CHECK(rx.lost_frames == 1);
  CHECK(e2e_receiver_check(&rx, protected_frame(5)) == e2e_status::ok_some_lost);  // delta 3 = max
  CHECK(rx.lost_frames == 2);
  CHECK(e2e_receiver_check(&rx, protected_frame(6)) == e2e_status::ok);
}

TEST_CASE("receiver: skipping beyond max delta is WRONG_SEQUENCE, then resynchronises", "[e2e]") {
  e2e_receiver rx{};
  e2e_receiver_init(&rx, test_data_id, 2);
  e2e_receiver_check(&rx, protected_frame(0));
  CHECK(e2e_receiver_check(&rx, protected_frame(3)) == e2e_status::wrong_sequence);  // delta 3 > 2
  CHECK(rx.last_counter == 3);
  CHECK(e2e_receiver_check(&rx, protected_frame(4)) == e2e_status::ok);
  // A counter going backwards is a large forward delta modulo 15.
  CHECK(e2e_receiver_check(&rx, protected_frame(2)) == e2e_status::wrong_sequence);  // delta 13
}

TEST_CASE("receiver: corrupted payload, wrong DataID and short frames are WRONG_CRC", "[e2e]") {
  e2e_receiver rx{};
  e2e_receiver_init(&rx, test_data_id, 2);
  CHECK(e2e_receiver_check(&rx, protected_frame(0)) == e2e_status::initial);
  can_frame bad = protected_frame(1);
  bad.data[5] = static_cast<std::uint8_t>(bad.data[5] ^ 0x04);  // one bit flip
  CHECK(e2e_receiver_check(&rx, bad) == e2e_status::wrong_crc);
  can_frame other = make_frame(0x21);
  REQUIRE(e2e_protect(&other, 0x4111, 1));  // a frame meant for another receiver
  CHECK(e2e_receiver_check(&rx, other) == e2e_status::wrong_crc);
  can_frame short_frame = protected_frame(1);
  short_frame.dlc = 1;
  CHECK(e2e_receiver_check(&rx, short_frame) == e2e_status::wrong_crc);
  // WRONG_CRC changed nothing: counter 1 is still the next expected.
  CHECK(rx.last_counter == 0);
  CHECK(e2e_receiver_check(&rx, protected_frame(1)) == e2e_status::ok);
  // Also before the first valid frame: a bad frame does not become the reference.
  e2e_receiver fresh{};
  e2e_receiver_init(&fresh, test_data_id, 2);
  CHECK(e2e_receiver_check(&fresh, bad) == e2e_status::wrong_crc);
  CHECK(fresh.waiting_first_data);
}

TEST_CASE("receiver: a cycle without a frame is NO_NEW_DATA and widens the allowed delta", "[e2e]") {
  e2e_receiver rx{};
  e2e_receiver_init(&rx, test_data_id, 1);
  CHECK(e2e_receiver_no_new_data(&rx) == e2e_status::no_new_data);  // before any frame too
  e2e_receiver_check(&rx, protected_frame(0));
  // max delta 1: a jump of 2 right away is a wrong sequence ...
  e2e_receiver a = rx;
  CHECK(e2e_receiver_check(&a, protected_frame(2)) == e2e_status::wrong_sequence);
  // ... but after one empty cycle (the sender's frame 1 was lost) the same jump is OK_SOME_LOST.
  CHECK(e2e_receiver_no_new_data(&rx) == e2e_status::no_new_data);
  CHECK(rx.allowed_delta == 2);
  CHECK(e2e_receiver_check(&rx, protected_frame(2)) == e2e_status::ok_some_lost);
  CHECK(rx.allowed_delta == 1);  // reset on acceptance
  for (int i = 0; i < 30; ++i) e2e_receiver_no_new_data(&rx);
  CHECK(rx.allowed_delta == 14);  // saturates
}

TEST_CASE("receiver: counter wraps 14 to 0", "[e2e]") {
  e2e_receiver rx{};
  e2e_receiver_init(&rx, test_data_id, 2);
  e2e_receiver_check(&rx, protected_frame(13));
  CHECK(e2e_receiver_check(&rx, protected_frame(14)) == e2e_status::ok);
  CHECK(e2e_receiver_check(&rx, protected_frame(0)) == e2e_status::ok);
  CHECK(e2e_receiver_check(&rx, protected_frame(1)) == e2e_status::ok);
  CHECK(e2e_receiver_check(&rx, protected_frame(13)) == e2e_status::wrong_sequence);  // 1 -> 13: delta 12
  CHECK(e2e_receiver_check(&rx, protected_frame(0)) == e2e_status::ok_some_lost);     // 13 -> 0: 14 lost
  CHECK(rx.lost_frames == 1);
}

TEST_CASE("receiver: counter 15 with a valid crc is WRONG_SEQUENCE and changes nothing", "[e2e]") {
  e2e_receiver rx{};
  e2e_receiver_init(&rx, test_data_id, 2);
  can_frame f15 = make_frame(0x21);
  f15.data[1] = static_cast<std::uint8_t>((f15.data[1] & 0xF0) | 0x0F);
  f15.data[0] = e2e_frame_crc(f15, test_data_id);  // a valid CRC: only the counter is wrong
  CHECK(e2e_receiver_check(&rx, f15) == e2e_status::wrong_sequence);
  CHECK(rx.waiting_first_data);
  CHECK(e2e_receiver_check(&rx, protected_frame(14)) == e2e_status::initial);
  CHECK(e2e_receiver_check(&rx, f15) == e2e_status::wrong_sequence);
  CHECK(e2e_receiver_check(&rx, protected_frame(0)) == e2e_status::ok);  // 14 -> 0, 15 skipped
}

TEST_CASE("max delta is clamped to 1..14 and statuses have names", "[e2e]") {
  e2e_receiver rx{};
  e2e_receiver_init(&rx, test_data_id, 0);
  CHECK(rx.max_delta == 1);
  e2e_receiver_init(&rx, test_data_id, 200);
  CHECK(rx.max_delta == 14);
  CHECK(std::strcmp(e2e_status_name(e2e_status::ok_some_lost), "OK_SOME_LOST") == 0);
  CHECK(std::strcmp(e2e_status_name(e2e_status::wrong_crc), "WRONG_CRC") == 0);
  CHECK(std::strcmp(e2e_status_name(static_cast<e2e_status>(99)), "UNKNOWN_E2E_STATUS") == 0);
  CHECK(e2e_status_usable(e2e_status::ok_some_lost));
  CHECK_FALSE(e2e_status_usable(e2e_status::repeated));
}
