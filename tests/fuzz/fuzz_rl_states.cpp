// Fuzz target: the trainer's files and checkpoint states, which a user hands back to the program
// (host/rl): demonstrations (parse_demonstrations), the float and fixed back ends' states
// (deserialize), the platoon env's state (restore_state, which replays episodes: one env, episodes of
// at most 40 steps here), the replay buffer's and the n-step queues' states, the CartPole env's state
// and a whole trainer checkpoint (restore_checkpoint). Input: byte 0 selects the parser (bits 0-2)
// and, with bit 7, reseals the blob: its last 8 bytes become the FNV-1a checksum of the rest, so the
// fuzzer gets past the checksum to the fields. Properties: no crash, no UB, no unbounded allocation; a
// refused input throws std::runtime_error and leaves the object as it was; an accepted one serializes
// back to the same bytes.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

#include "cpsdrive/host/rl/byte_io.hpp"
#include "cpsdrive/host/rl/cartpole.hpp"
#include "cpsdrive/host/rl/demonstrations.hpp"
#include "cpsdrive/host/rl/fixed_backend.hpp"
#include "cpsdrive/host/rl/float_backend.hpp"
#include "cpsdrive/host/rl/n_step.hpp"
#include "cpsdrive/host/rl/platoon_vector_env.hpp"
#include "cpsdrive/host/rl/trainer.hpp"
#include "fuzz_check.hpp"
#include "fuzz_rl_trainer.hpp"

namespace rl = cpsdrive::host::rl;

namespace {

rl::float_backend& float_net() {
  static rl::float_backend b([] {
    rl::float_backend_config c;
    c.n_inputs = 4;
    c.n_actions = 2;
    c.hidden = {8};
    return c;
  }());
  return b;
}

rl::fixed_backend<>& fixed_net() {
  static rl::fixed_backend<> b;
  return b;
}

rl::platoon_vector_env& env() {
  static rl::platoon_vector_env e(
      [] {
        cpsdrive::sim::env_config c;
        c.world.max_episode_steps = 40;
        c.world.traffic_cars = 2;
        return c;
      }(),
      1);
  return e;
}

rl::replay_buffer& replay() {
  static rl::replay_buffer b(rl::replay_config{8, 4, true, 0.6, 1e-6, 1});
  return b;
}

rl::n_step_assembler& queues() {
  static rl::n_step_assembler q(2, 4, 3, 0.9);
  return q;
}

rl::cartpole_vector_env& cartpole() {
  static rl::cartpole_vector_env e = [] {
    rl::cartpole_vector_env env(2);
    rl::matrix_f obs;
    env.reset({1, 2}, obs);
    return env;
  }();
  return e;
}

// A small CartPole trainer (the fuzz seeds hold its checkpoint after 300 steps: fuzz_make_seeds).
struct small_trainer {
  rl::float_backend net{[] {
    rl::float_backend_config c;
    c.hidden = {8};
    return c;
  }()};
  rl::cartpole_vector_env env{2};
  rl::dqn_trainer trainer{net, env, fuzz_trainer_config()};
};

small_trainer& trainer() {
  static small_trainer t;
  return t;
}

template <class Load, class Save>
void check_state(const std::string& blob, Load load, Save save) {
  const std::string before = save();
  try {
    load(blob);
  } catch (const std::runtime_error&) {
    FUZZ_CHECK(save() == before);  // all or nothing
    return;
  }
  FUZZ_CHECK(save() == blob);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  std::string blob(reinterpret_cast<const char*>(data + 1), size - 1);
  if ((data[0] & 0x80u) != 0 && blob.size() >= 8) {
    const std::uint64_t sum = rl::fnv1a64(std::string_view(blob).substr(0, blob.size() - 8));
    std::memcpy(blob.data() + blob.size() - 8, &sum, 8);
  }
  switch (data[0] & 7u) {
    case 0:
      try {
        const rl::demonstration_set set = rl::parse_demonstrations(blob, "fuzz input");
        FUZZ_CHECK(rl::demonstrations_bytes(set) == blob);
      } catch (const std::runtime_error&) {
      }
      break;
    case 1:
      check_state(
          blob, [](const std::string& b) { float_net().deserialize(b); },
          [] { return float_net().serialize(); });
      break;
    case 2:
      check_state(
          blob, [](const std::string& b) { fixed_net().deserialize(b); },
          [] { return fixed_net().serialize(); });
      break;
    case 4:
      check_state(
          blob, [](const std::string& b) { replay().restore_state(b); },
          [] { return replay().save_state(); });
      break;
    case 5:
      check_state(
          blob, [](const std::string& b) { queues().restore_state(b); },
          [] { return queues().save_state(); });
      break;
    case 6:
      check_state(
          blob, [](const std::string& b) { cartpole().restore_state(b); },
          [] { return cartpole().save_state(); });
      break;
    case 7: {
      std::string user;
      check_state(
          blob, [&user](const std::string& b) { user = trainer().trainer.restore_checkpoint(b); },
          [&user] { return trainer().trainer.save_checkpoint(user); });
      break;
    }
    default: {
      static bool started = false;
      if (!started) {
        cpsdrive::host::rl::matrix_f obs;
        env().reset({1}, obs);
        started = true;
      }
      check_state(
          blob, [](const std::string& b) { env().restore_state(b); }, [] { return env().save_state(); });
      break;
    }
  }
  return 0;
}
