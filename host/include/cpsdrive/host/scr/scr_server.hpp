// cpsdrive::host::scr_server: the simulator behind TORCS' scr_server UDP protocol, so that existing
// SCR clients (gym_torcs' snakeoil, the SCR C++/Java/Python clients) drive the cpsdrive world as
// they drive TORCS. One client at a time, one world, one tick per control period.
//
// Per tick, in scr_server's drive() order: send the state, wait up to `answer_timeout` (wall clock)
// for the control reply (none: the last controls are reused and the timeout is counted), apply the
// controls, step the world 20 ms. The session, the mapping and what differs from TORCS:
// docs/scr-protocol.md, section "UDP server".
//
// The class advances one unit of work per step() call so that tests can drive it in-process
// (deterministically, by queueing the client's datagrams before calling step()); run() loops.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include "cpsdrive/host/scr/scr_bridge.hpp"
#include "cpsdrive/host/scr/scr_codec.hpp"
#include "cpsdrive/sim/conditions.hpp"
#include "cpsdrive/sim/world.hpp"

namespace cpsdrive::host {

// What the world does when the client sends (meta 1).
enum class restart_seed : unsigned char {
  same,  // reset with the same seed: the same race again (what restarting a TORCS race gives)
  next,  // seed + 1 per restart: a new traffic layout and leader profile each episode
};

struct scr_server_options {
  std::string bind_address = "0.0.0.0";
  std::uint16_t port = 3001;  // 0: an ephemeral port (see scr_server::port())
  std::string track = "oval";
  std::uint64_t seed = 0;
  sim::conditions_config conditions{};  // weather, sensor noise, actuation delay, cut-ins
  std::uint64_t max_steps = 0;          // ticks in total (over restarts) before ***shutdown***; 0 = no limit
  std::chrono::milliseconds answer_timeout{10};
  bool realtime = false;      // pace ticks to 20 ms of wall time (otherwise as fast as the client answers)
  bool end_on_crash = false;  // ***shutdown*** when the ego collides or leaves the road
  scr::scr_gearbox gearbox = scr::scr_gearbox::manual;
  restart_seed on_restart = restart_seed::same;
  // A client that vanishes without (meta 1) (killed, crashed, its host gone) would hold the server
  // for good. After this many consecutive ticks without a reply from it (100 = 1 s at the default
  // 10 ms timeout), the client counts as lost: another sender's init then starts a new race for
  // that sender (world reset as on a restart). Before that, other senders are ignored, so a second
  // client cannot hijack a live session. 0 = never hand over.
  std::uint64_t lost_after_ticks = 100;
  // How long one step() waits for an identification before returning step_outcome::waiting.
  std::chrono::milliseconds init_poll{100};
};

// Counters, as a snapshot (safe to read from another thread while the server runs).
struct scr_server_stats {
  std::uint64_t steps = 0;              // world steps (ticks) over the server's life
  std::uint64_t episode_steps = 0;      // ticks since the last identification
  std::uint64_t timeouts = 0;           // ticks without a control reply in time
  std::uint64_t garbage = 0;            // datagrams ignored: unparseable, wrong sender, oversized
  std::uint64_t identifications = 0;    // ***identified*** replies sent
  std::uint64_t restarts = 0;           // (meta 1) handled
  std::uint64_t controls_received = 0;  // control messages applied
  std::uint64_t takeovers = 0;          // a lost client replaced by a new one (lost_after_ticks)
};

enum class step_outcome : unsigned char {
  waiting,     // no client identified yet (or again after a restart); nothing happened
  identified,  // a client identified: ***identified*** sent, the next step() sends the first state
  ticked,      // state sent, controls applied (or reused), world stepped
  restarted,   // (meta 1): ***restart*** sent, world reset, waiting for a new identification
  finished,    // ***shutdown*** sent (max steps, crash, stop()); further step() calls do nothing
};

class scr_server {
 public:
  // Builds the world (throws sim::track_error for an unknown track) and binds the UDP socket
  // (throws std::runtime_error naming the address when it is invalid or taken).
  explicit scr_server(scr_server_options options);
  ~scr_server();
  scr_server(const scr_server&) = delete;
  scr_server& operator=(const scr_server&) = delete;

  // The bound port (the real one when options.port was 0) and address.
  std::uint16_t port() const;
  std::string bound_address() const;

  // One unit of work (see step_outcome). Never throws for anything a client sends.
  step_outcome step();
  // step() until finished.
  void run();
  // Asks the server to finish: the next step() (at most one wait slice later in run()) sends
  // ***shutdown*** to the client, if there is one, and returns finished. Only stores an atomic
  // flag, so it may be called from another thread or from a signal handler.
  void stop() noexcept { stop_requested_.store(true); }
  bool finished() const noexcept { return finished_.load(); }

  scr_server_stats stats() const;
  const sim::world& world() const { return world_; }
  const scr_server_options& options() const { return options_; }
  // True between an identification and the next restart or the end.
  bool client_identified() const noexcept { return identified_.load(); }

 private:
  struct impl;  // the Asio socket and buffers (keeps Boost out of this header)
  step_outcome wait_for_init();
  step_outcome tick();
  step_outcome finish();
  bool client_lost() const;
  void identify_sender(const scr::scr_init& init);
  void reset_race();
  void send_text(std::string_view text);
  void count(std::atomic<std::uint64_t>& counter) { counter.fetch_add(1, std::memory_order_relaxed); }

  scr_server_options options_;
  sim::world world_;
  std::unique_ptr<impl> impl_;
  scr::scr_race_clock clock_{};
  sim::range_beams beams_;
  scr::scr_sensors sensors_{};
  scr::scr_controls last_controls_{};  // reused on a timeout; defaults until the first reply
  std::uint64_t seed_ = 0;
  std::uint64_t silent_ticks_ = 0;  // consecutive ticks without a valid reply from the client
  std::chrono::steady_clock::time_point next_tick_{};  // --realtime schedule

  std::atomic<bool> stop_requested_{false};
  std::atomic<bool> finished_{false};
  std::atomic<bool> identified_{false};
  std::atomic<std::uint64_t> steps_{0}, episode_steps_{0}, timeouts_{0}, garbage_{0}, identifications_{0},
      restarts_{0}, controls_received_{0}, takeovers_{0};
};

}  // namespace cpsdrive::host
