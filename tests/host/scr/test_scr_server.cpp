// The scr_server session over real loopback UDP (host/include/cpsdrive/host/scr/scr_server.hpp). Most cases
// drive the server one step() at a time in the test thread: the client queues its datagram first, so the
// server finds it within its answer timeout deterministically, whatever the machine's load. The
// threaded cases check run()/stop() and a silent client. Timing assertions are one-sided (the
// server went on, it did not block) rather than exact wall times.
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <string>
#include <thread>

#include <catch2/catch.hpp>

#include "cpsdrive/base/splitmix64.hpp"
#include "cpsdrive/host/scr/scr_server.hpp"
#include "scr_test_client.hpp"

using namespace cpsdrive;
using namespace std::chrono_literals;
using host::step_outcome;
using test::scr_test_client;

namespace {

const std::string identified{"***identified***\0", 17};
const std::string restart{"***restart***\0", 14};
const std::string shutdown{"***shutdown***\0", 15};
constexpr auto wait = 500ms;  // generous: a datagram on loopback arrives in microseconds

host::scr_server_options test_options() {
  host::scr_server_options o;
  o.bind_address = "127.0.0.1";
  o.port = 0;
  o.init_poll = 20ms;
  return o;
}

// A state message: NUL-terminated, shorter than the SCR client's 1000-byte buffer, parsed.
test::parsed_state expect_state(const std::optional<std::string>& d) {
  REQUIRE(d.has_value());
  REQUIRE(!d->empty());
  REQUIRE(d->back() == '\0');
  REQUIRE(d->size() < 1000);
  REQUIRE(d->find('\0') == d->size() - 1);
  test::parsed_state s = test::parse_state(std::string_view(*d).substr(0, d->size() - 1));
  REQUIRE(s.ok);
  REQUIRE(s.names == test::scr_state_groups());
  return s;
}

// Identifies `c` with `init` and checks the exact reply.
void identify(host::scr_server& srv, const scr_test_client& c, std::string_view init = "SCR(init)") {
  c.send(init, srv.port());
  REQUIRE(srv.step() == step_outcome::identified);
  REQUIRE(c.receive(wait) == identified);
}

// Queues `control`, runs one tick, returns the state the tick sent.
test::parsed_state tick_with(host::scr_server& srv, const scr_test_client& c, std::string_view control) {
  c.send(control, srv.port());
  REQUIRE(srv.step() == step_outcome::ticked);
  return expect_state(c.receive(wait));
}

}  // namespace

TEST_CASE("scr server answers only datagrams starting with SCR, with identified and its NUL", "[host][scr]") {
  host::scr_server srv(test_options());
  REQUIRE(srv.port() != 0);
  scr_test_client c;

  c.send("hello", srv.port());
  c.send("(accel 1)", srv.port());
  c.send("scr(init)", srv.port());
  for (int i = 0; i < 3; ++i) CHECK(srv.step() == step_outcome::waiting);
  CHECK(!c.receive(50ms).has_value());
  CHECK(srv.stats().garbage == 3);
  CHECK(srv.stats().identifications == 0);
  CHECK(!srv.client_identified());

  c.send("SCR(init -90 -80 -70 -60 -50 -40 -30 -20 -10 0 10 20 30 40 50 60 70 80 90)", srv.port());
  REQUIRE(srv.step() == step_outcome::identified);
  const auto reply = c.receive(wait);
  REQUIRE(reply.has_value());
  CHECK(*reply == identified);
  CHECK(reply->size() == 17);
  CHECK(!c.receive(30ms).has_value());  // nothing else until the first tick
  CHECK(srv.client_identified());
  CHECK(srv.stats().identifications == 1);
}

TEST_CASE("scr server state message has the 19 groups and follows the init angles", "[host][scr]") {
  host::scr_server srv(test_options());
  scr_test_client c;
  identify(srv, c);  // default angles -90..90
  const double vx_kmh = srv.world().state().ego.vx_mps * 3.6;
  const test::parsed_state s = tick_with(srv, c, "(accel 0.5)(gear 6)");
  REQUIRE(s.values.at("opponents").size() == 36);
  REQUIRE(s.values.at("track").size() == 19);
  REQUIRE(s.values.at("wheelSpinVel").size() == 4);
  REQUIRE(s.values.at("focus").size() == 5);
  for (const char* one : {"angle", "curLapTime", "damage", "distFromStart", "distRaced", "fuel", "gear",
                          "lastLapTime", "racePos", "rpm", "speedX", "speedY", "speedZ", "trackPos", "z"}) {
    CHECK(s.values.at(one).size() == 1);
  }
  // The reset state on the oval's first straight, in the rightmost of three 3.7 m lanes.
  CHECK(s.get("distRaced") == 0.0);
  CHECK(s.get("trackPos") == Approx(-2.0 / 3.0).margin(1e-5));
  CHECK(s.get("speedX") == Approx(vx_kmh).epsilon(1e-5));
  CHECK(s.get("track", 0) == Approx(9.25).margin(1e-3));       // -90: the left edge
  CHECK(s.get("track", 9) == Approx(200.0));                   // straight ahead: out of range
  CHECK(s.get("track", 18) == Approx(1.85).margin(1e-3));      // +90: the right edge
  CHECK(s.get("opponents", 18) == Approx(44.5).margin(1e-3));  // the leader, 40 m gap + 4.5 m
  CHECK(s.get("focus", 0) == -1.0);

  // A second session with custom angles: every sensor at -45 (left) reads 9.25 * sqrt(2).
  host::scr_server srv2(test_options());
  scr_test_client c2;
  identify(srv2, c2,
           "SCR(init -45 -45 -45 -45 -45 -45 -45 -45 -45 -45 -45 -45 -45 -45 -45 -45 -45 -45 -45.0)");
  const test::parsed_state s2 = tick_with(srv2, c2, "(accel 0.5)");
  for (std::size_t i = 0; i < 19; ++i)
    CHECK(s2.get("track", i) == Approx(9.25 * std::sqrt(2.0)).margin(1e-3));
}

TEST_CASE("scr server applies missing control fields as defaults, gear 1", "[host][scr]") {
  host::scr_server srv(test_options());
  scr_test_client c;
  identify(srv, c);
  const test::parsed_state s0 = tick_with(srv, c, "(accel 1)");
  CHECK(s0.get("gear") == 6);  // the reset state: the world starts the car in top gear
  // Only (accel 1): gear 1, steer 0, brake 0 took effect in the step after the first state.
  const test::parsed_state s1 = tick_with(srv, c, "(accel 1)");
  CHECK(s1.get("gear") == 1);
  CHECK(std::abs(s1.get("angle")) < 1e-6);
  CHECK(s1.get("trackPos") == Approx(s0.get("trackPos")).margin(1e-5));
  // snakeoil writes every value with %.3f; gear 3.000 is gear 3.
  tick_with(srv, c,
            "(accel 0.500)(brake 0.000)(gear 3.000)(steer 0.000)(clutch 0.000)(focus -90 0 90)(meta 0.000)");
  const test::parsed_state s3 = tick_with(srv, c, "(gear 3.000)(brake 1.000)");
  CHECK(s3.get("gear") == 3);
  // Full brakes over 20 ticks (0.4 s, about 17 km/h at 12 m/s2) slow the car by far more than
  // coasting would (drag: well under 1 km/h).
  test::parsed_state s4 = s3;
  for (int i = 0; i < 20; ++i) s4 = tick_with(srv, c, "(gear 3)(brake 1)");
  CHECK(s4.get("speedX") < s3.get("speedX") - 10.0);
  CHECK(srv.stats().timeouts == 0);
  CHECK(srv.stats().controls_received == 24);
}

TEST_CASE("scr server reuses the last controls when the client is silent and counts the timeout",
          "[host][scr]") {
  host::scr_server srv(test_options());
  scr_test_client c;
  identify(srv, c);
  tick_with(srv, c, "(gear 2)(accel 0)");
  CHECK(srv.stats().timeouts == 0);
  // Silent client: the tick still completes (after about the 10 ms timeout) and reuses gear 2,
  // where a default (all-missing) control would have put gear 1.
  for (int i = 0; i < 3; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    REQUIRE(srv.step() == step_outcome::ticked);
    const auto dt = std::chrono::steady_clock::now() - t0;
    CHECK(dt >= 5ms);  // it did wait for an answer
    CHECK(dt < 2s);    // and did not block
    const test::parsed_state s = expect_state(c.receive(wait));
    if (i > 0) CHECK(s.get("gear") == 2);
  }
  CHECK(srv.stats().timeouts == 3);
  CHECK(srv.stats().steps == 4);
}

TEST_CASE("scr server keeps ticking in its own thread while the client stays silent", "[host][scr]") {
  host::scr_server srv(test_options());
  scr_test_client c;
  c.send("SCR(init)", srv.port());
  std::thread server([&] { srv.run(); });
  REQUIRE(c.receive(2s) == identified);
  // No answers at all: states keep coming, one per timeout. Wait for four of them (the first three
  // answers then timed out); the 30 s limit only turns a hang into a failure.
  int states = 0;
  const auto limit = std::chrono::steady_clock::now() + 30s;
  while (states < 4 && std::chrono::steady_clock::now() < limit) {
    if (const auto d = c.receive(1s)) {
      expect_state(d);
      ++states;
    }
  }
  srv.stop();
  server.join();
  CHECK(states == 4);
  CHECK(srv.stats().timeouts >= 3);
  CHECK(srv.stats().steps >= 3);
  // After stop(): ***shutdown*** (possibly behind a last state).
  std::optional<std::string> last;
  while (const auto d = c.receive(200ms)) last = d;
  CHECK(last == shutdown);
  CHECK(srv.finished());
}

TEST_CASE("scr server restarts on meta 1, then needs a new init and starts the race again", "[host][scr]") {
  host::scr_server srv(test_options());
  scr_test_client c;
  identify(srv, c);
  test::parsed_state s;
  for (int i = 0; i < 20; ++i) s = tick_with(srv, c, "(accel 1)(gear 4)");
  CHECK(s.get("distRaced") > 5.0);

  c.send("(meta 1)", srv.port());
  REQUIRE(srv.step() == step_outcome::restarted);
  expect_state(c.receive(wait));  // the tick's state went out before the answer was read
  CHECK(c.receive(wait) == restart);
  CHECK(srv.stats().restarts == 1);
  CHECK(!srv.client_identified());

  // Controls are not an identification: ignored until the client sends SCR again.
  c.send("(accel 1)", srv.port());
  CHECK(srv.step() == step_outcome::waiting);
  CHECK(!c.receive(30ms).has_value());
  identify(srv, c);
  const test::parsed_state r = tick_with(srv, c, "(accel 1)");
  CHECK(r.get("distRaced") == 0.0);
  CHECK(r.get("distFromStart") == Approx(0.0).margin(1e-3));  // same seed: the same start
  CHECK(r.get("curLapTime") == 0.0);
  CHECK(srv.stats().identifications == 2);
}

TEST_CASE("scr server sends shutdown after max steps and then stays finished", "[host][scr]") {
  host::scr_server_options o = test_options();
  o.max_steps = 3;
  host::scr_server srv(o);
  scr_test_client c;
  identify(srv, c);
  c.send("(accel 1)", srv.port());
  REQUIRE(srv.step() == step_outcome::ticked);
  c.send("(accel 1)", srv.port());
  REQUIRE(srv.step() == step_outcome::ticked);
  c.send("(accel 1)", srv.port());
  REQUIRE(srv.step() == step_outcome::finished);
  for (int i = 0; i < 3; ++i) expect_state(c.receive(wait));
  CHECK(c.receive(wait) == shutdown);
  CHECK(srv.step() == step_outcome::finished);
  CHECK(!c.receive(30ms).has_value());
  CHECK(srv.stats().steps == 3);
}

TEST_CASE("scr server ignores garbage datagrams and strangers and the session goes on", "[host][scr]") {
  host::scr_server srv(test_options());
  scr_test_client c;
  scr_test_client stranger;
  identify(srv, c);
  tick_with(srv, c, "(gear 2)");

  std::string random_bytes(300, '\0');
  base::splitmix64 rng(42);
  for (char& b : random_bytes) b = static_cast<char>(rng.next() & 0xffu);
  // Tick 1: random bytes, an empty datagram and a 64 KB one before the real answer.
  c.send(random_bytes, srv.port());
  c.send("", srv.port());
  c.send(std::string(65000, 'x'), srv.port());
  const test::parsed_state s1 = tick_with(srv, c, "(gear 4)");
  CHECK(srv.stats().garbage == 3);
  // Tick 2: an oversized datagram that would parse, and a second socket's control and init.
  c.send("(gear 5)" + std::string(65000, ' '), srv.port());
  stranger.send("(gear 5)", srv.port());
  stranger.send("SCR(init)", srv.port());
  const test::parsed_state s2 = tick_with(srv, c, "(gear 4)");
  CHECK(srv.stats().garbage == 6);
  CHECK(srv.stats().timeouts == 0);
  CHECK(!stranger.receive(30ms).has_value());  // strangers get nothing
  const test::parsed_state s3 = tick_with(srv, c, "(gear 4)");
  CHECK(s2.get("gear") == 4);
  CHECK(s3.get("gear") == 4);
  CHECK(srv.stats().identifications == 1);
  CHECK(s1.get("gear") == 2);
}

TEST_CASE("scr server identifies its client again when it resends its init", "[host][scr]") {
  host::scr_server srv(test_options());
  scr_test_client c;
  identify(srv, c);
  c.send("SCR(init 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0)", srv.port());
  c.send("(accel 1)", srv.port());
  REQUIRE(srv.step() == step_outcome::ticked);
  expect_state(c.receive(wait));
  CHECK(c.receive(wait) == identified);
  const test::parsed_state s = tick_with(srv, c, "(accel 1)");
  for (std::size_t i = 0; i < 19; ++i) CHECK(s.get("track", i) == Approx(200.0));  // all straight ahead
  CHECK(srv.stats().timeouts == 0);
}

TEST_CASE("scr server stop before any client finishes without sending", "[host][scr]") {
  host::scr_server srv(test_options());
  std::thread server([&] { srv.run(); });
  std::this_thread::sleep_for(30ms);
  const auto t0 = std::chrono::steady_clock::now();
  srv.stop();
  server.join();
  CHECK(std::chrono::steady_clock::now() - t0 < 2s);
  CHECK(srv.finished());
  CHECK(srv.stats().steps == 0);
}

TEST_CASE("scr server refuses a port that is taken, naming it", "[host][scr]") {
  host::scr_server first(test_options());
  host::scr_server_options o = test_options();
  o.port = first.port();
  try {
    host::scr_server second(o);
    FAIL("a second server bound the same port");
  } catch (const std::runtime_error& e) {
    CHECK_THAT(e.what(), Catch::Contains(std::to_string(first.port())));
  }
}

TEST_CASE("scr server with realtime pacing takes at least 20 ms of wall time per tick", "[host][scr]") {
  host::scr_server_options o = test_options();
  o.realtime = true;
  host::scr_server srv(o);
  scr_test_client c;
  identify(srv, c);
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 5; ++i) tick_with(srv, c, "(accel 1)");
  CHECK(std::chrono::steady_clock::now() - t0 >= 90ms);  // 5 ticks: 100 ms, less timer granularity
  CHECK(srv.stats().timeouts == 0);
}

TEST_CASE("scr server runs the race in the configured weather with the actuation delay", "[host][scr]") {
  host::scr_server_options o = test_options();
  o.conditions.fixed_weather = sim::weather::rain;
  o.conditions.actuation_delay_steps = 2;
  host::scr_server srv(o);
  CHECK(srv.world().state().conditions.sky == sim::weather::rain);
  CHECK(srv.world().state().conditions.effects.surface.mu == 0.7);
  scr_test_client c;
  identify(srv, c);
  // Full brake from the start: with a 2-tick delay the car only starts braking on the third tick.
  for (int k = 0; k < 3; ++k) {
    tick_with(srv, c, "(brake 1)(accel 0)");
    CHECK(srv.world().state().ego_controls.brake == (k >= 2 ? 1.0 : 0.0));
  }
}

TEST_CASE("scr server hands a lost client's session to a new client with a new race", "[host][scr]") {
  host::scr_server_options o = test_options();
  o.lost_after_ticks = 3;
  host::scr_server srv(o);
  scr_test_client first;
  scr_test_client second;
  identify(srv, first);
  test::parsed_state s;
  for (int i = 0; i < 10; ++i) s = tick_with(srv, first, "(accel 1)(gear 4)");
  CHECK(s.get("distRaced") > 2.0);

  // The first client vanishes without (meta 1). While it is not yet lost, another sender's init is
  // a stranger's datagram: ignored, and the race goes on for the first client.
  second.send("SCR(init)", srv.port());
  REQUIRE(srv.step() == step_outcome::ticked);
  CHECK(!second.receive(30ms).has_value());
  CHECK(srv.stats().takeovers == 0);
  for (int i = 0; i < 2; ++i) REQUIRE(srv.step() == step_outcome::ticked);  // 3 silent ticks in all
  CHECK(srv.stats().timeouts == 3);

  // Now it is lost: the next init from anyone takes over, in a new race from the start.
  second.send("SCR(init)", srv.port());
  REQUIRE(srv.step() == step_outcome::identified);
  CHECK(second.receive(wait) == identified);
  CHECK(srv.stats().takeovers == 1);
  CHECK(srv.stats().identifications == 2);
  const test::parsed_state r = tick_with(srv, second, "(accel 1)");
  CHECK(r.get("distRaced") == 0.0);
  CHECK(r.get("curLapTime") == 0.0);
  // The old client is now the stranger: its late controls are ignored and it gets no states.
  while (first.receive(30ms)) {
  }
  first.send("(accel 0)(brake 1)", srv.port());
  tick_with(srv, second, "(accel 1)");
  CHECK(!first.receive(30ms).has_value());
  CHECK(srv.stats().episode_steps == 2);
}

TEST_CASE("scr server with lost-after 0 never hands the session over", "[host][scr]") {
  host::scr_server_options o = test_options();
  o.lost_after_ticks = 0;
  host::scr_server srv(o);
  scr_test_client first;
  scr_test_client second;
  identify(srv, first);
  for (int i = 0; i < 5; ++i) REQUIRE(srv.step() == step_outcome::ticked);  // silent
  second.send("SCR(init)", srv.port());
  REQUIRE(srv.step() == step_outcome::ticked);
  CHECK(!second.receive(30ms).has_value());
  CHECK(srv.stats().takeovers == 0);
  CHECK(srv.stats().garbage == 1);
}
