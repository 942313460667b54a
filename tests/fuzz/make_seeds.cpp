// Writes the generated seed files of the fuzz corpora (tests/fuzz/corpus/<target>/): the built-in
// tracks in text form, valid CAN frame sequences from the firmware codec, and a valid weight image of
// the default network. Run by hand when a format changes (docs/fuzzing.md); the output is committed.
// Usage: fuzz_make_seeds <corpus folder>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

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
  std::printf("fuzz_make_seeds: wrote seeds under %s\n", root.string().c_str());
  return 0;
}
