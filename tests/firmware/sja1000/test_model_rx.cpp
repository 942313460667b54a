// The SJA1000 model's reception against the datasheet: the 64-byte RX FIFO with RMC and RBSA, frames
// laid out back to back and wrapping, data overrun, the acceptance filter in its four configurations.
#include <catch2/catch.hpp>

#include "cpsdrive/board/sja1000_acceptance.hpp"
#include "sja1000_bench.hpp"

using namespace sja1000_test;
using cpsdrive::board::sja1000_acceptance;
using cpsdrive::board::sja1000_frame;

TEST_CASE("sja1000 model stores frames back to back in the RX FIFO", "[sja1000][model][rx]") {
  model_bench b;
  b.start(0xFF);
  const auto f1 = make_frame(0x123, {0xA1, 0xA2});
  const auto f2 = make_frame(0x7FF, {});
  const auto f3 = make_frame(0x001, {1, 2, 3, 4, 5, 6, 7, 8});
  b.can.deliver(f1);
  b.can.deliver(f2);
  b.can.deliver(f3);
  CHECK(b.rd(RMC) == 3);
  CHECK(b.rd(RBSA) == 0);
  CHECK((b.rd(SR) & 0x01) == 0x01);  // RBS
  // RAM layout: info, ID.28..21, ID.20..18|RTR, data
  CHECK(b.rd(RX_RAM + 0) == 0x02);
  CHECK(b.rd(RX_RAM + 1) == 0x24);
  CHECK(b.rd(RX_RAM + 2) == 0x60);
  CHECK(b.rd(RX_RAM + 3) == 0xA1);
  CHECK(b.rd(RX_RAM + 4) == 0xA2);
  CHECK(b.rd(RX_RAM + 5) == 0x00);
  CHECK(b.rd(RX_RAM + 6) == 0xFF);
  CHECK(b.rd(RX_RAM + 7) == 0xE0);
  CHECK(same_frame(b.window(), f1));
  b.wr(CMR, 0x04);
  CHECK(b.rd(RMC) == 2);
  CHECK(b.rd(RBSA) == 5);
  CHECK(same_frame(b.window(), f2));
  b.wr(CMR, 0x04);
  CHECK(b.rd(RBSA) == 8);
  CHECK(same_frame(b.window(), f3));
  b.wr(CMR, 0x04);
  CHECK(b.rd(RMC) == 0);
  CHECK(b.rd(RBSA) == 19);
  CHECK((b.rd(SR) & 0x01) == 0);
  b.wr(CMR, 0x04);  // releasing an empty FIFO changes nothing
  CHECK(b.rd(RBSA) == 19);
}

TEST_CASE("sja1000 model RX FIFO wraps round its 64 bytes", "[sja1000][model][rx]") {
  model_bench b;
  b.start(0xFF);
  for (int i = 0; i < 4; ++i) b.can.deliver(make_frame(0x100, {1, 2, 3, 4, 5, 6, 7, 8}));
  for (int i = 0; i < 4; ++i) b.wr(CMR, 0x04);
  b.can.deliver(make_frame(0x200, {1, 2, 3, 4, 5, 6, 7}));  // 10 bytes: 44..53
  b.wr(CMR, 0x04);
  REQUIRE(b.rd(RBSA) == 54);
  const auto across = make_frame(0x5A5, {0x10, 0x20, 0x30, 0x40, 0x50, 0x60, 0x70, 0x80});
  b.can.deliver(across);  // 54..63, then 0
  CHECK(b.rd(RX_RAM + 54) == 0x08);
  CHECK(b.rd(RX_RAM + 63) == 0x70);
  CHECK(b.rd(RX_RAM + 0) == 0x80);
  CHECK(same_frame(b.window(), across));
  b.wr(CMR, 0x04);
  CHECK(b.rd(RBSA) == 1);
}

TEST_CASE("sja1000 model signals data overrun when a frame does not fit", "[sja1000][model][rx]") {
  model_bench b;
  b.start(0xFF);
  const auto big = make_frame(0x300, {1, 2, 3, 4, 5, 6, 7, 8});  // 11 bytes
  for (int i = 0; i < 5; ++i) b.can.deliver(big);                // 55 of 64
  CHECK(b.rd(RMC) == 5);
  CHECK((b.rd(SR) & 0x02) == 0);
  b.can.deliver(make_frame(0x301, {1, 2, 3, 4, 5, 6, 7, 8}));
  CHECK((b.rd(SR) & 0x02) == 0x02);  // DOS
  CHECK(b.rd(IR) == 0x09);           // DOI, RI
  CHECK(b.rd(RMC) == 5);
  CHECK(b.can.stats().frames_overrun == 1);
  b.can.deliver(big);  // lost again, but DOS is already set: no new DOI
  CHECK(b.rd(IR) == 0x01);
  b.can.deliver(make_frame(0x302, {}));  // 3 bytes still fit
  CHECK(b.rd(RMC) == 6);
  b.wr(CMR, 0x08);  // CDO
  CHECK((b.rd(SR) & 0x02) == 0);
  b.can.deliver(big);
  CHECK(b.rd(IR) == 0x09);
  CHECK(b.can.stats().frames_overrun == 3);
  for (int i = 0; i < 5; ++i) {
    CHECK(b.window().id == 0x300);
    b.wr(CMR, 0x04);
  }
  CHECK(b.window().id == 0x302);
}

TEST_CASE("sja1000 model RX FIFO holds exactly 64 bytes", "[sja1000][model][rx]") {
  model_bench b;
  b.start(0xFF);
  for (int i = 0; i < 5; ++i) b.can.deliver(make_frame(0x300, {1, 2, 3, 4, 5, 6, 7, 8}));  // 55 bytes
  b.can.deliver(make_frame(0x301, {1, 2, 3, 4, 5, 6}));                                    // 9 more: full
  CHECK(b.rd(RMC) == 6);
  CHECK((b.rd(SR) & 0x02) == 0);
  b.can.deliver(make_frame(0x302, {}));  // not even 3 bytes left
  CHECK((b.rd(SR) & 0x02) == 0x02);
  CHECK(b.rd(RMC) == 6);
}

TEST_CASE("sja1000 model empties the RX FIFO when entering reset mode", "[sja1000][model][rx]") {
  model_bench b;
  b.start(0xFF);
  b.can.deliver(make_frame(0x1, {1}));
  b.can.deliver(make_frame(0x2, {2}));
  b.wr(CMR, 0x04);
  REQUIRE(b.rd(RBSA) == 4);
  b.wr(MOD, 0x09);
  CHECK(b.rd(RMC) == 0);
  CHECK(b.rd(RBSA) == 4);  // the start address survives a software reset
  CHECK((b.rd(SR) & 0x01) == 0);
  b.can.deliver(make_frame(0x3, {3}));  // not receiving in reset mode
  CHECK(b.can.stats().frames_missed == 1);
}

namespace {

sja1000_frame std_frame(std::uint32_t id, std::vector<std::uint8_t> data, bool rtr = false) {
  sja1000_frame f;
  f.id = id;
  f.rtr = rtr;
  f.dlc = static_cast<std::uint8_t>(data.size());
  for (std::size_t i = 0; i < data.size(); ++i) f.data[i] = data[i];
  return f;
}

sja1000_frame ext_frame(std::uint32_t id, bool rtr = false) {
  sja1000_frame f;
  f.id = id;
  f.extended = true;
  f.rtr = rtr;
  return f;
}

}  // namespace

TEST_CASE("sja1000 single filter compares id RTR and two data bytes of standard frames",
          "[sja1000][model][filter]") {
  // ID 0x123 = ID.28..21 0x24, ID.20..18 0b011; data byte 1 must be 0x55, data byte 2 free.
  // ACR1's low nibble is unused: garbage there must not matter.
  const sja1000_acceptance a{{0x24, 0x6F, 0x55, 0x00}, {0x00, 0x00, 0x00, 0xFF}, true};
  CHECK(sja1000_accepts(a, std_frame(0x123, {0x55, 0x99})));
  CHECK_FALSE(sja1000_accepts(a, std_frame(0x123, {0x56, 0x99})));
  CHECK_FALSE(sja1000_accepts(a, std_frame(0x122, {0x55})));
  CHECK(sja1000_accepts(a, std_frame(0x123, {})));              // no data byte: nothing to compare
  CHECK_FALSE(sja1000_accepts(a, std_frame(0x123, {}, true)));  // RTR compared
  CHECK_FALSE(sja1000_accepts(a, ext_frame(0x123)));
}

TEST_CASE("sja1000 single filter compares 29 id bits and RTR of extended frames",
          "[sja1000][model][filter]") {
  const std::uint32_t id = 0x1ABCDEF5;
  const sja1000_acceptance a{
      {static_cast<std::uint8_t>(id >> 21), static_cast<std::uint8_t>(id >> 13),
       static_cast<std::uint8_t>(id >> 5), static_cast<std::uint8_t>((id & 0x1F) << 3)},
      {0x00, 0x00, 0x00, 0x03},
      true};
  CHECK(sja1000_accepts(a, ext_frame(id)));
  CHECK_FALSE(sja1000_accepts(a, ext_frame(id ^ 1)));
  CHECK_FALSE(sja1000_accepts(a, ext_frame(id ^ (1u << 28))));
  CHECK_FALSE(sja1000_accepts(a, ext_frame(id, true)));
}

TEST_CASE("sja1000 dual filter has id and first data byte in filter 1 and id in filter 2",
          "[sja1000][model][filter]") {
  // filter 1: ID 0x100 with data byte 1 = 0xA5 (high nibble in ACR1.3..0, low nibble in ACR3.3..0)
  // filter 2: ID 0x200 (ACR2, ACR3.7..4), data frames only
  const sja1000_acceptance a{{0x20, 0x0A, 0x40, 0x05}, {0x00, 0x00, 0x00, 0x00}, false};
  CHECK(sja1000_accepts(a, std_frame(0x100, {0xA5, 0x01})));
  CHECK_FALSE(sja1000_accepts(a, std_frame(0x100, {0xA6})));
  CHECK_FALSE(sja1000_accepts(a, std_frame(0x100, {0x65})));
  CHECK(sja1000_accepts(a, std_frame(0x100, {})));  // passes filter 1 up to the RTR bit
  CHECK(sja1000_accepts(a, std_frame(0x200, {0x77})));
  CHECK_FALSE(sja1000_accepts(a, std_frame(0x200, {}, true)));
  CHECK_FALSE(sja1000_accepts(a, std_frame(0x201, {0xA5})));
}

TEST_CASE("sja1000 dual filter compares ID.28..13 of extended frames", "[sja1000][model][filter]") {
  const std::uint32_t id1 = 0x12345678;
  const std::uint32_t id2 = 0x0ABCDEF0;
  const sja1000_acceptance a{{static_cast<std::uint8_t>(id1 >> 21), static_cast<std::uint8_t>(id1 >> 13),
                              static_cast<std::uint8_t>(id2 >> 21), static_cast<std::uint8_t>(id2 >> 13)},
                             {0x00, 0x00, 0x00, 0x00},
                             false};
  CHECK(sja1000_accepts(a, ext_frame(id1)));
  CHECK(sja1000_accepts(a, ext_frame(id1 ^ 0x1FFF)));  // ID.12..0 not compared
  CHECK(sja1000_accepts(a, ext_frame(id2, true)));     // nor RTR
  CHECK_FALSE(sja1000_accepts(a, ext_frame(id1 ^ 0x2000)));
}

TEST_CASE("sja1000 model filters received frames by MOD.AFM and ACR AMR", "[sja1000][model][filter]") {
  for (const bool single : {true, false}) {
    model_bench b;
    b.start(0xFF, single ? 0x08 : 0x00);
    b.wr(MOD, single ? 0x09 : 0x01);
    // ID 0x123 exactly, RTR and data don't care in single mode; in dual mode the same bytes make
    // filter 2 a "don't care" everywhere.
    const std::uint8_t code[4] = {0x24, 0x60, 0x00, 0x00};
    const std::uint8_t mask[4] = {0x00, 0x1F, 0xFF, 0xFF};
    for (unsigned i = 0; i < 4; ++i) {
      b.wr(ACR0 + i, code[i]);
      b.wr(AMR0 + i, mask[i]);
    }
    b.wr(MOD, single ? 0x08 : 0x00);
    b.after(11 * cycles_per_bit_500k);
    b.can.deliver(make_frame(0x123, {1}));
    b.can.deliver(make_frame(0x124, {1}));
    CHECK(b.rd(RMC) == (single ? 1 : 2));
    CHECK(b.can.stats().frames_filtered == (single ? 1U : 0U));
  }
}
