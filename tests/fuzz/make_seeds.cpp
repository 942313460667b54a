// Writes the generated seed files of the fuzz corpora (tests/fuzz/corpus/<target>/): the built-in
// tracks in text form, valid CAN frame sequences from the firmware codec, and a valid weight image of
// the default network. Run by hand when a format changes (docs/fuzzing.md); the output is committed.
// Usage: fuzz_make_seeds <corpus folder>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cpsdrive/fw/app/telemetry.h"
#include "cpsdrive/fw/board_map.h"
#include "cpsdrive/fw/can_db.h"
#include "cpsdrive/fw/can_messages.h"
#include "cpsdrive/hls/ddqn_top.hpp"
#include "cpsdrive/hls/weight_image.hpp"
#include "cpsdrive/host/rl/cartpole.hpp"
#include "cpsdrive/host/rl/demonstrations.hpp"
#include "cpsdrive/host/rl/fixed_backend.hpp"
#include "cpsdrive/host/rl/float_backend.hpp"
#include "cpsdrive/host/rl/n_step.hpp"
#include "cpsdrive/host/rl/platoon_vector_env.hpp"
#include "cpsdrive/host/rl/trainer.hpp"
#include "cpsdrive/sim/track.hpp"
#include "fuzz_rl_trainer.hpp"

namespace fs = std::filesystem;
namespace fw = cpsdrive::fw;

namespace {
void write(const fs::path& path, const std::vector<std::uint8_t>& bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}
void put_frame(std::vector<std::uint8_t>& out, const fw::can_frame& f) {
  out.push_back(static_cast<std::uint8_t>(f.id & 0xFFu));
  out.push_back(static_cast<std::uint8_t>(f.id >> 8));
  out.push_back(f.dlc);
  for (std::uint8_t b : f.data) out.push_back(b);
}
void put_le(std::vector<std::uint8_t>& out, std::uint32_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

// The ECU's inputs: ten control steps of SENSOR frames as fuzz_ecu_frames reads them, telemetry
// records as the UART carries them, and the smallest rv32 executable the ELF loader accepts.
void ecu_seeds(const fs::path& root) {
  for (std::uint8_t flags : {std::uint8_t{1}, std::uint8_t{3}}) {
    std::vector<std::uint8_t> seq{flags};
    for (std::uint8_t k = 1; k <= 10; ++k) {
      const auto counter = static_cast<std::uint8_t>(k % 15);
      fw::sensor_ego ego{counter, fw::sensor_ego_gear::gear_5, 30.0F, 0.0F, 0.05F, 0.01F};
      fw::sensor_gap gap{counter, false, 40.0F - k, -1.0F};
      fw::sensor_beams_a a{counter, 60.0F, 50.0F, 40.0F, 80.0F};
      fw::sensor_beams_b b{counter, 120.0F, 80.0F, 40.0F, 50.0F, 60.0F};
      fw::sensor_encoder_imu e{counter, static_cast<std::uint16_t>(100 * k), 0.01F, 0.2F, 0.0F};
      fw::can_frame f[5]{};
      const bool ok = fw::encode_sensor_ego(ego, &f[0]) == fw::codec_status::ok &&
                      fw::encode_sensor_gap(gap, &f[1]) == fw::codec_status::ok &&
                      fw::encode_sensor_beams_a(a, &f[2]) == fw::codec_status::ok &&
                      fw::encode_sensor_beams_b(b, &f[3]) == fw::codec_status::ok &&
                      fw::encode_sensor_encoder_imu(e, &f[4]) == fw::codec_status::ok;
      if (!ok) {
        std::fprintf(stderr, "fuzz_make_seeds: cannot encode the ECU's sensor frames\n");
        std::exit(1);
      }
      for (int i = 0; i < 5; ++i) {
        seq.push_back(i == 0 ? 20 : 0);  // milliseconds before the frame
        put_frame(seq, f[i]);
      }
    }
    write(root / "fuzz_ecu_frames" / (flags == 1 ? "steps.bin" : "steps_with_timeouts.bin"), seq);
  }

  std::vector<std::uint8_t> uart{0x41, 0x00};  // a stray byte and a delimiter first
  for (std::uint32_t n = 0; n < 3; ++n) {
    fw::telemetry_record r{2,
                           5,
                           0,
                           100 * n,
                           2000 * n,
                           static_cast<std::int32_t>(1948 * n),
                           -3,
                           1200,
                           -120,
                           static_cast<std::uint16_t>(n),
                           0,
                           static_cast<std::uint8_t>(n % 2 == 0 ? 0x89 : 0x09),  // leds
                           7791,                                                 // speed_mmps
                           fw::telemetry_version};
    std::uint8_t frame[fw::telemetry_frame_max];
    const std::size_t len = fw::telemetry_encode(&r, frame, sizeof frame);
    uart.insert(uart.end(), frame, frame + len);
  }
  write(root / "fuzz_telemetry" / "records.bin", uart);

  // ELF32, little-endian, RISC-V executable: one PT_LOAD of 8 bytes (nop; ebreak) at the ROM's base,
  // with 8 more bytes of memory size than file size.
  std::vector<std::uint8_t> elf{0x7F, 'E', 'L', 'F', 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  put_le(elf, 2, 2);                    // e_type EXEC
  put_le(elf, 243, 2);                  // e_machine RISC-V
  put_le(elf, 1, 4);                    // e_version
  put_le(elf, fw::board::rom_base, 4);  // e_entry
  put_le(elf, 52, 4);                   // e_phoff
  put_le(elf, 0, 4);                    // e_shoff
  put_le(elf, 0, 4);                    // e_flags
  put_le(elf, 52, 2);                   // e_ehsize
  put_le(elf, 32, 2);                   // e_phentsize
  put_le(elf, 1, 2);                    // e_phnum
  put_le(elf, 40, 2);                   // e_shentsize
  put_le(elf, 0, 2);                    // e_shnum
  put_le(elf, 0, 2);                    // e_shstrndx
  put_le(elf, 1, 4);                    // p_type LOAD
  put_le(elf, 84, 4);                   // p_offset
  put_le(elf, fw::board::rom_base, 4);  // p_vaddr
  put_le(elf, fw::board::rom_base, 4);  // p_paddr
  put_le(elf, 8, 4);                    // p_filesz
  put_le(elf, 16, 4);                   // p_memsz
  put_le(elf, 5, 4);                    // p_flags R+X
  put_le(elf, 4, 4);                    // p_align
  put_le(elf, 0x00000013u, 4);          // nop
  put_le(elf, 0x00100073u, 4);          // ebreak
  write(root / "fuzz_elf_image" / "minimal.elf", elf);
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_make_seeds <corpus folder>\n");
    return 2;
  }
  const fs::path root(argv[1]);

  for (const std::string& name : cpsdrive::sim::builtin_track_names()) {
    const std::string text = cpsdrive::sim::to_text(cpsdrive::sim::builtin_track(name));
    write(root / "fuzz_track_text" / (name + ".track"), std::vector<std::uint8_t>(text.begin(), text.end()));
  }

  // Per message: three consecutive frames (alive counters 0, 1, 2), every signal at 0 (or its minimum).
  std::vector<std::uint8_t> all{2};  // max_delta 3
  for (std::size_t m = 0; m < fw::message_count; ++m) {
    const fw::message_desc& msg = fw::message_table[m];
    std::vector<std::uint8_t> seq{2};
    for (std::uint8_t counter = 0; counter < 3; ++counter) {
      double values[fw::max_signals_per_message] = {};
      for (std::size_t i = 0; i < msg.signal_count; ++i) {  // 0 where it is in range, else the minimum
        const fw::signal_desc& sig = fw::signal_table[msg.first_signal + i];
        values[i] = (sig.min <= 0.0 && 0.0 <= sig.max) ? 0.0 : sig.min;
      }
      if (msg.e2e) values[1] = counter;
      fw::can_frame f{};
      if (fw::encode_message(msg.id, values, msg.signal_count, &f) != fw::codec_status::ok) {
        std::fprintf(stderr, "fuzz_make_seeds: cannot encode %s\n", msg.name);
        return 1;
      }
      put_frame(seq, f);
      if (counter == 0) put_frame(all, f);
    }
    write(root / "fuzz_can_rx" / (std::string(msg.name) + ".bin"), seq);
  }
  write(root / "fuzz_can_rx" / "all_messages.bin", all);

  namespace hls = cpsdrive::hls;
  using C = hls::top_config;
  static hls::ddqn_core<C> core{};
  std::vector<std::int32_t> image(hls::weight_image_words<C>());
  hls::store_weight_image<C>(core.online_master, image.data());
  for (const std::uint8_t mode : {std::uint8_t{0}, std::uint8_t{1}}) {
    std::vector<std::uint8_t> bytes{mode};
    for (std::int32_t w : image) {
      for (unsigned b = 0; b < 4; ++b)
        bytes.push_back(static_cast<std::uint8_t>(static_cast<std::uint32_t>(w) >> (8 * b)));
    }
    write(root / "fuzz_weight_image" / (mode == 0 ? "zero_weights.img" : "zero_weights_resealed.img"), bytes);
  }
  // The trainer's files and states (fuzz_rl_states): byte 0 the parser, bit 7 reseal.
  namespace rl = cpsdrive::host::rl;
  const auto state_seed = [&](std::uint8_t selector, const std::string& blob, const std::string& name) {
    for (const std::uint8_t reseal : {std::uint8_t{0}, std::uint8_t{0x80}}) {
      std::vector<std::uint8_t> bytes{static_cast<std::uint8_t>(selector | reseal)};
      bytes.insert(bytes.end(), blob.begin(), blob.end());
      write(root / "fuzz_rl_states" / (name + (reseal ? "_resealed" : "") + ".bin"), bytes);
    }
  };
  cpsdrive::sim::env_config short_env;
  short_env.world.max_episode_steps = 40;
  short_env.world.traffic_cars = 2;
  rl::record_options ro;
  ro.steps = 30;
  state_seed(0, rl::demonstrations_bytes(rl::record_demonstrations(short_env, ro)), "demonstrations");
  rl::float_backend_config fc;
  fc.n_inputs = 4;
  fc.n_actions = 2;
  fc.hidden = {8};
  state_seed(1, rl::float_backend(fc).serialize(), "float_state");
  state_seed(2, rl::fixed_backend<>().serialize(), "fixed_state");
  rl::platoon_vector_env env(short_env, 1);
  cpsdrive::host::rl::matrix_f obs;
  env.reset({1}, obs);
  rl::vector_step step;
  for (int k = 0; k < 10; ++k) env.step({4}, step);
  state_seed(3, env.save_state(), "env_state");
  rl::replay_buffer replay(rl::replay_config{8, 4, true, 0.6, 1e-6, 1});
  const float s4[4] = {0.1f, 0.2f, 0.3f, 0.4f};
  for (int k = 0; k < 11; ++k) replay.add(s4, static_cast<std::uint32_t>(k % 2), 0.5f, s4, k == 10, 0.9f);
  state_seed(4, replay.save_state(), "replay_state");
  rl::n_step_assembler queues(2, 4, 3, 0.9);
  queues.push(0, s4, 1, 1.0f, s4, false, false, replay);
  state_seed(5, queues.save_state(), "nstep_state");
  rl::cartpole_vector_env cartpole(2);
  cartpole.reset({1, 2}, obs);
  state_seed(6, cartpole.save_state(), "cartpole_state");
  rl::float_backend_config tc;
  tc.hidden = {8};
  rl::float_backend trainer_net(tc);
  rl::cartpole_vector_env trainer_env(2);
  rl::dqn_trainer trainer(trainer_net, trainer_env, fuzz_trainer_config());
  trainer.run(300);
  state_seed(7, trainer.save_checkpoint("user"), "trainer_checkpoint");
  ecu_seeds(root);
  std::printf("fuzz_make_seeds: wrote seeds under %s\n", root.string().c_str());
  return 0;
}
