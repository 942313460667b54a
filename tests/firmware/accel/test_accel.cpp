// The DDQN accelerator: its model's ap_ctrl_hs block against the Vitis semantics, and the firmware's
// driver running the committed network through it, checked against the kernel called directly.
#include <catch2/catch.hpp>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <random>
#include <vector>

#include "cpsdrive/board/board_bus.hpp"
#include "cpsdrive/board/ddqn_accel_model.hpp"
#include "cpsdrive/board/hosted_cpu.hpp"
#include "cpsdrive/board/memory_region.hpp"
#include "cpsdrive/fw/board_map.h"
#include "cpsdrive/fw/drivers/ddqn_accel.h"
#include "cpsdrive/hls/ddqn_execute.hpp"
#include "cpsdrive/hls/ddqn_top.hpp"

namespace fw = cpsdrive::fw;
namespace hls = cpsdrive::hls;
using namespace cpsdrive::board;

namespace {

std::vector<std::uint8_t> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  REQUIRE(in.good());
  return {std::istreambuf_iterator<char>(in), {}};
}

std::uint32_t board_cycles() {
  return static_cast<std::uint32_t>(hosted_cpu::current()->bus().now());
}

struct rig {
  board_bus bus;
  memory_region flash{"weights_flash", fw::board::weights_flash_size, true};
  ddqn_accel_model accel{bus};
  hosted_cpu cpu{bus};
  rig() {
    bus.map(fw::board::weights_flash_base, fw::board::weights_flash_size, flash);
    accel.map_on(bus);
  }
  std::uint32_t reg(std::uint32_t off) {
    std::uint32_t v = 0;
    REQUIRE(bus.read(fw::board::accel_ctrl_base + off, 4, &v));
    return v;
  }
  void set(std::uint32_t off, std::uint32_t v) { REQUIRE(bus.write(fw::board::accel_ctrl_base + off, v, 4)); }
};

const std::string weights_dir = CPSDRIVE_SOURCE_DIR "/host/weights/";
constexpr std::uint32_t timeout = 100000;  // 1 ms at 100 MHz

}  // namespace

TEST_CASE("accelerator model follows ap_ctrl_hs", "[firmware][accel]") {
  rig r;
  CHECK(r.reg(fw::xddqn_ctrl) == fw::xddqn_ctrl_ap_idle);  // reset: idle, nothing done
  r.set(fw::xddqn_op, hls::DDQN_OP_SYNC_TARGET);
  CHECK(r.reg(fw::xddqn_op) == hls::DDQN_OP_SYNC_TARGET);
  r.set(fw::xddqn_gie, 1);
  r.set(fw::xddqn_ier, fw::xddqn_irq_ap_done);
  r.set(fw::xddqn_ctrl, fw::xddqn_ctrl_ap_start);
  CHECK(r.reg(fw::xddqn_ctrl) == fw::xddqn_ctrl_ap_start);  // running: not idle, start held
  CHECK_FALSE(r.accel.irq().level());
  const cycles lat = ddqn_accel_model::latency(hls::DDQN_OP_SYNC_TARGET, 0, 0);
  CHECK(r.accel.next_event() == lat);
  r.bus.advance_to(lat - 1);
  CHECK((r.reg(fw::xddqn_ctrl) & fw::xddqn_ctrl_ap_done) == 0);
  r.bus.advance_to(lat);
  CHECK(r.accel.irq().level());
  const std::uint32_t c = r.reg(fw::xddqn_ctrl);
  CHECK(c == (fw::xddqn_ctrl_ap_done | fw::xddqn_ctrl_ap_idle | fw::xddqn_ctrl_ap_ready |
              fw::xddqn_ctrl_interrupt));
  // ap_done and ap_ready clear on read; the interrupt stays until ISR is toggled.
  CHECK(r.reg(fw::xddqn_ctrl) == (fw::xddqn_ctrl_ap_idle | fw::xddqn_ctrl_interrupt));
  CHECK(r.reg(fw::xddqn_isr) == fw::xddqn_irq_ap_done);  // ap_ready is not enabled in IER
  r.set(fw::xddqn_isr, fw::xddqn_irq_ap_done);
  CHECK(r.reg(fw::xddqn_isr) == 0);
  CHECK_FALSE(r.accel.irq().level());
  // status_out valid once, clear on read.
  CHECK(r.reg(fw::xddqn_status_out) == hls::DDQN_ST_OK);
  CHECK(r.reg(fw::xddqn_status_out_ctrl) == 1);
  CHECK(r.reg(fw::xddqn_status_out_ctrl) == 0);
  // An unknown op finishes with its status.
  r.set(fw::xddqn_op, 77);
  r.set(fw::xddqn_ctrl, fw::xddqn_ctrl_ap_start);
  r.bus.advance_to(r.bus.now() + ddqn_accel_model::latency(77, 0, 0));
  CHECK(r.reg(fw::xddqn_status_out) == hls::DDQN_ST_BAD_OP);
}

TEST_CASE("accelerator model auto restart runs back to back", "[firmware][accel]") {
  rig r;
  r.set(fw::xddqn_op, hls::DDQN_OP_SYNC_TARGET);
  r.set(fw::xddqn_ctrl, fw::xddqn_ctrl_ap_start | fw::xddqn_ctrl_auto_restart);
  const cycles lat = ddqn_accel_model::latency(hls::DDQN_OP_SYNC_TARGET, 0, 0);
  r.bus.advance_to(5 * lat);
  CHECK(r.accel.runs_completed() == 5);
  r.set(fw::xddqn_ctrl, 0);  // auto_restart off: the run in flight is the last
  r.bus.advance_to(7 * lat);
  CHECK(r.accel.runs_completed() == 6);
  CHECK((r.reg(fw::xddqn_ctrl) & fw::xddqn_ctrl_ap_idle) != 0);
}

TEST_CASE("accelerator driver runs the committed network bit for bit", "[firmware][accel]") {
  rig r;
  const std::vector<std::uint8_t> image = read_file(weights_dir + "default16.img");
  REQUIRE(image.size() == 4 * hls::top_image_words);
  r.flash.load(0, image);

  // The reference: the kernel called directly with the same image.
  using C = hls::top_config;
  static hls::ddqn_core<C> ref{};
  std::vector<std::int32_t> words(hls::top_image_words);
  std::memcpy(words.data(), image.data(), image.size());
  REQUIRE(hls::load_weight_image<C>(ref, words.data(), hls::top_image_words) == hls::DDQN_ST_OK);

  fw::ddqn_accel a{};
  r.cpu.run([&] {
    fw::ddqn_accel_init(&a, fw::board::accel_ctrl_base, fw::board::accel_bram_state, board_cycles);
    REQUIRE(fw::ddqn_accel_load_weights(&a, fw::board::weights_flash_base, hls::top_image_words, timeout) ==
            fw::ddqn_accel_ok);
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> element(-1200, 1200);  // about -1.2 .. 1.2 in in_t
    for (int n = 0; n < 200; ++n) {
      std::int16_t obs[16];
      C::in_t x[16];
      for (int i = 0; i < 16; ++i) {
        obs[i] = static_cast<std::int16_t>(element(rng));
        x[i] = hls::from_raw_bits<C::in_t>(obs[i]);
      }
      std::uint32_t action = 99;
      std::int32_t q[9];
      REQUIRE(fw::ddqn_accel_infer(&a, obs, timeout, &action, q) == fw::ddqn_accel_ok);
      C::q_t q_ref[9];
      const std::uint32_t a_ref = hls::qnet_infer<C>(ref.online, x, q_ref);
      CHECK(action == a_ref);
      for (int k = 0; k < 9; ++k) CHECK(q[k] == static_cast<std::int32_t>(hls::to_raw_bits(q_ref[k])));
    }
  });
  CHECK(a.stats.runs == 201);
  // The time the driver saw is the modelled latency plus at most a few polls.
  const cycles lat = ddqn_accel_model::latency(hls::DDQN_OP_INFER, 0, 0);
  CHECK(a.stats.last_cycles >= lat);
  CHECK(a.stats.last_cycles <= lat + 40);
  CHECK(r.cpu.bus_errors() == 0);
}

TEST_CASE("accelerator driver reports corrupt and foreign weight images", "[firmware][accel]") {
  rig r;
  std::vector<std::uint8_t> image = read_file(weights_dir + "default16.img");
  fw::ddqn_accel a{};
  SECTION("a flipped bit fails the checksum") {
    image[1000] ^= 0x10;
    r.flash.load(0, image);
    r.cpu.run([&] {
      fw::ddqn_accel_init(&a, fw::board::accel_ctrl_base, fw::board::accel_bram_state, board_cycles);
      CHECK(fw::ddqn_accel_load_weights(&a, fw::board::weights_flash_base, hls::top_image_words, timeout) ==
            fw::ddqn_accel_bad_status);
    });
    CHECK(a.stats.last_status == hls::DDQN_ST_BAD_CHECKSUM);
  }
  SECTION("the paper's 12-input network is another layout") {
    const std::vector<std::uint8_t> paper = read_file(weights_dir + "paper12.img");
    r.flash.load(0, paper);
    r.cpu.run([&] {
      fw::ddqn_accel_init(&a, fw::board::accel_ctrl_base, fw::board::accel_bram_state, board_cycles);
      CHECK(fw::ddqn_accel_load_weights(&a, fw::board::weights_flash_base, hls::top_image_words, timeout) ==
            fw::ddqn_accel_bad_status);
    });
    CHECK(a.stats.last_status == hls::DDQN_ST_BAD_LAYOUT);
  }
  SECTION("an image address with no memory behind it is a master bus error") {
    r.cpu.run([&] {
      fw::ddqn_accel_init(&a, fw::board::accel_ctrl_base, fw::board::accel_bram_state, board_cycles);
      CHECK(fw::ddqn_accel_load_weights(&a, 0x10000000u, hls::top_image_words, timeout) ==
            fw::ddqn_accel_bad_status);
    });
    CHECK(a.stats.last_status == hls::DDQN_ST_BAD_MAGIC);
    CHECK(r.accel.master_bus_errors() == hls::top_image_words);
  }
}

TEST_CASE("accelerator driver times out on a hung core and then reports it busy", "[firmware][accel]") {
  rig r;
  r.accel.set_stalled(true);
  fw::ddqn_accel a{};
  r.cpu.run([&] {
    fw::ddqn_accel_init(&a, fw::board::accel_ctrl_base, fw::board::accel_bram_state, board_cycles);
    const std::int16_t obs[16] = {};
    std::uint32_t action = 0;
    const std::uint32_t t0 = board_cycles();
    CHECK(fw::ddqn_accel_infer(&a, obs, 5000, &action, nullptr) == fw::ddqn_accel_timeout);
    const std::uint32_t waited = board_cycles() - t0;
    CHECK(waited > 5000);
    CHECK(waited < 5100);
    CHECK(fw::ddqn_accel_infer(&a, obs, 5000, &action, nullptr) == fw::ddqn_accel_busy);
  });
  CHECK(a.stats.timeouts == 1);
  CHECK(a.stats.busy == 1);
}
