// The fixed-point back end (host/include/cpsdrive/host/rl/fixed_backend.hpp) and the weight image on
// the host (weight_image_io.hpp): the kernel's operations behind q_backend, agreement with the float
// back end, the options the kernel cannot honour refused by name, checkpoints, image files.
#include <catch2/catch.hpp>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "cpsdrive/base/splitmix64.hpp"
#include "cpsdrive/golden/ddqn_float.hpp"
#include "cpsdrive/host/rl/fixed_backend.hpp"
#include "cpsdrive/host/rl/float_backend.hpp"
#include "cpsdrive/host/rl/weight_image_io.hpp"

using namespace cpsdrive;
using namespace cpsdrive::host::rl;
using C = hls::qnet_default_config;

namespace {

constexpr unsigned n_in = C::dims[0];
constexpr unsigned n_out = C::dims[C::n_layers];

transition_batch random_batch(std::size_t n, std::uint64_t seed) {
  base::splitmix64 rng(seed);
  transition_batch b;
  b.resize(n_in, static_cast<Eigen::Index>(n));
  for (Eigen::Index j = 0; j < b.states.cols(); ++j) {
    for (Eigen::Index i = 0; i < n_in; ++i) {
      b.states(i, j) = static_cast<float>(rng.next_uniform(-1.0, 1.0));
      b.next_states(i, j) = static_cast<float>(rng.next_uniform(-1.0, 1.0));
    }
    b.actions[static_cast<std::size_t>(j)] = static_cast<std::uint32_t>(rng.next_below(n_out));
    b.rewards[j] = static_cast<float>(rng.next_uniform(-1.0, 1.0));
    b.discounts[j] = 0.99f;
    b.dones[j] = (j % 7 == 0) ? 1.0f : 0.0f;
  }
  return b;
}

float_backend_config float_config(std::uint64_t seed) {
  float_backend_config c;
  c.n_inputs = n_in;
  c.n_actions = n_out;
  c.hidden = {C::dims[1], C::dims[2]};
  c.optimizer.kind = optimizer_kind::sgd_momentum;
  c.optimizer.momentum = 0.9;
  c.seed = seed;
  return c;
}

// The paper's 12-input network, to make an image of another layout.
struct twelve_inputs : C {
  static constexpr unsigned dims[C::n_layers + 1] = {12, 32, 32, 9};
};

// The golden float model holding the fixed back end's current master weights (online and target equal,
// as after a load), and the batch as the kernel sees it (states, rewards quantized to its types).
golden::ddqn_float<float> golden_of(fixed_backend<C>& fx) {
  const std::vector<std::int32_t> image = fx.weight_image();
  hls::ddqn_core<C> core{};
  REQUIRE(hls::load_weight_image<C>(core, image.data(), static_cast<std::uint32_t>(image.size())) ==
          hls::DDQN_ST_OK);
  return golden::ddqn_float<float>(golden::to_float_params<float>(core.online_master));
}

std::vector<golden::float_transition<float>> golden_batch(const transition_batch& b) {
  std::vector<golden::float_transition<float>> out(b.size());
  for (std::size_t k = 0; k < b.size(); ++k) {
    const auto j = static_cast<Eigen::Index>(k);
    C::in_t q[n_in];
    auto& t = out[k];
    t.state.resize(n_in);
    t.next_state.resize(n_in);
    golden::quantize_state<C>(b.states.col(j).data(), q);
    for (unsigned i = 0; i < n_in; ++i) t.state[i] = static_cast<float>(q[i].to_double());
    golden::quantize_state<C>(b.next_states.col(j).data(), q);
    for (unsigned i = 0; i < n_in; ++i) t.next_state[i] = static_cast<float>(q[i].to_double());
    t.action = b.actions[k];
    t.reward = static_cast<float>(C::reward_t(static_cast<double>(b.rewards[j])).to_double());
    t.done = b.dones[j] != 0.0f;
    t.expert = !b.expert.empty() && b.expert[k] != 0;
  }
  return out;
}

float as_hyper(float v) {
  return static_cast<float>(C::hyper_t(static_cast<double>(v)).to_double());
}

struct temp_dir {
  std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("cpsdrive-fixed-" + std::to_string(::getpid()));
  temp_dir() { std::filesystem::create_directories(path); }
  ~temp_dir() { std::filesystem::remove_all(path); }
};

}  // namespace

TEST_CASE("fixed back end starts from the float initialisation of its seed within the conversion error",
          "[rl][fixed]") {
  fixed_backend<C> fx({0.9f, 7, true});
  float_backend fl(float_config(7));
  CHECK(fx.conversion().parameters == hls::qnet_dims<C>::n_params());
  CHECK(fx.conversion().saturated_forward == 0);
  // 16-bit forward weights with 13 fraction bits, rounded from 24-bit masters: half an LSB of each.
  CHECK(fx.conversion().max_abs_error_forward <= std::ldexp(1.0, -14) + std::ldexp(1.0, -25));
  const transition_batch b = random_batch(32, 1);
  matrix_f q_fixed, q_float;
  fx.q_values(b.states, q_fixed);
  fl.q_values(b.states, q_float);
  REQUIRE(q_fixed.rows() == n_out);
  REQUIRE(q_fixed.cols() == 32);
  CHECK((q_fixed - q_float).cwiseAbs().maxCoeff() < 0.01f);
}

TEST_CASE("fixed back end trains through the kernel like the float back end with SGD momentum",
          "[rl][fixed]") {
  fixed_backend<C> fx({0.9f, 3, true});
  float_backend fl(float_config(3));
  train_options o;
  o.learning_rate = 0.02f;
  const transition_batch b = random_batch(32, 5);
  double loss_first = 0, loss_last = 0, float_loss_last = 0;
  for (int step = 0; step < 40; ++step) {
    const train_report rx = fx.train(b, o);
    const train_report rl = fl.train(b, o);
    if (step == 0) {
      loss_first = rx.loss;
      CHECK(rx.loss == Approx(rl.loss).epsilon(0.01));
      REQUIRE(rx.td_errors.size() == 32);
      for (std::size_t k = 0; k < 32; ++k) CHECK(rx.td_errors[k] == Approx(rl.td_errors[k]).margin(0.01));
      CHECK(rx.mean_q_taken == Approx(rl.mean_q_taken).margin(0.01));
    }
    loss_last = rx.loss;
    float_loss_last = rl.loss;
    if (step % 10 == 9) {
      fx.update_target(0.5f);
      fl.update_target(0.5f);
    }
  }
  CHECK(loss_last < 0.8 * loss_first);  // the same batch over and over: it is being learned
  CHECK(loss_last == Approx(float_loss_last).epsilon(0.05));  // as fast as in float
  matrix_f q_fixed, q_float;
  fx.q_values(b.states, q_fixed);
  fl.q_values(b.states, q_float);
  CHECK((q_fixed - q_float).cwiseAbs().maxCoeff() < 0.05f);
}

TEST_CASE("fixed back end refuses what the kernel cannot do and names it", "[rl][fixed]") {
  fixed_backend<C> fx;
  transition_batch b = random_batch(8, 2);
  train_options o;
  const auto refused = [&](const train_options& opt, const transition_batch& batch, const std::string& why) {
    try {
      fx.train(batch, opt);
      FAIL("accepted: " << why);
    } catch (const std::invalid_argument& e) {
      CHECK(std::string(e.what()).find(why) != std::string::npos);
    }
  };
  train_options dqn = o;
  dqn.target = td_target::dqn;
  refused(dqn, b, "Double DQN");
  train_options mse = o;
  mse.loss = td_loss::mse;
  refused(mse, b, "fixed at synthesis");
  train_options clip = o;
  clip.max_grad_norm = 10.0f;
  refused(clip, b, "clip");
  transition_batch weighted = b;
  weighted.weights = vector_f::Ones(8);
  refused(o, weighted, "importance weights");
  transition_batch mixed = b;
  mixed.discounts[3] = 0.5f;
  refused(o, mixed, "one discount per batch");
  refused(o, random_batch(C::max_batch + 1, 3), "batch of 65");
  train_options wide_margin = o;
  wide_margin.margin = 2.0f;
  refused(wide_margin, b, "margin 2.000000 is outside the kernel's hyper_t range [0, 2)");
  train_options negative_weight = o;
  negative_weight.margin_weight = -0.25f;
  refused(negative_weight, b, "margin_weight -0.250000 is outside the kernel's hyper_t range [0, 2)");
  train_options nan_weight = o;
  nan_weight.margin_weight = std::nanf("");
  refused(nan_weight, b, "margin_weight");
  transition_batch short_flags = b;
  short_flags.expert.assign(3, 1);
  refused(o, short_flags, "expert flags for 3 transitions in a batch of 8");
  matrix_f q;
  CHECK_THROWS_AS(fx.q_values(matrix_f::Zero(12, 1), q), std::invalid_argument);
  CHECK_THROWS_AS(fx.update_target(0.0f), std::invalid_argument);
}

TEST_CASE("fixed back end checkpoint resumes bit-identically and refuses corrupt states", "[rl][fixed]") {
  fixed_backend<C> a({0.9f, 11, true});
  train_options o;
  o.learning_rate = 0.005f;
  for (int k = 0; k < 5; ++k) a.train(random_batch(16, 100 + static_cast<std::uint64_t>(k)), o);
  const std::string saved = a.serialize();
  fixed_backend<C> b({0.9f, 99, true});
  b.deserialize(saved);
  for (int k = 5; k < 10; ++k) {
    a.train(random_batch(16, 100 + static_cast<std::uint64_t>(k)), o);
    b.train(random_batch(16, 100 + static_cast<std::uint64_t>(k)), o);
    a.update_target(0.1f);
    b.update_target(0.1f);
  }
  CHECK(a.serialize() == b.serialize());
  CHECK(a.weight_image() == b.weight_image());

  const std::string before = b.serialize();
  std::string corrupt = saved;
  corrupt[corrupt.size() / 2] ^= 0x40;
  CHECK_THROWS_WITH(b.deserialize(corrupt), Catch::Contains("checksum mismatch"));
  CHECK_THROWS_WITH(b.deserialize(saved.substr(0, 10)), Catch::Contains("truncated"));
  float_backend fl(float_config(1));
  CHECK_THROWS_WITH(b.deserialize(fl.serialize()), Catch::Contains("wrong tag"));
  CHECK(b.serialize() == before);  // nothing half loaded
}

TEST_CASE("weight image round trip from a float network through a file", "[rl][fixed]") {
  temp_dir dir;
  float_backend fl(float_config(21));
  weight_conversion_report rep;
  const std::vector<std::int32_t> words = weight_image_from<C>(fl.learner().online(), &rep);
  CHECK(words.size() == hls::weight_image_words<C>());
  CHECK(static_cast<std::uint32_t>(words[0]) == hls::weight_image_magic);
  CHECK(rep.max_abs_error_master <= std::ldexp(1.0, -25) * 1.0001);  // half an LSB of 24 fraction bits
  const auto file = dir.path / "w.img";
  write_weight_image_file(file, words);
  CHECK(std::filesystem::file_size(file) == words.size() * 4);
  const std::vector<std::int32_t> back = read_weight_image_file<C>(file);
  CHECK(back == words);
  mlp<float> net(kernel_dims<C>());
  weight_image_to<C>(back, net, "test");
  CHECK((net.params() - fl.learner().online().params()).cwiseAbs().maxCoeff() <= std::ldexp(1.0f, -24));

  // The fixed back end loads the same image and answers with the converted network.
  fixed_backend<C> fx;
  fx.load_weight_image(back);
  CHECK(fx.weight_image() == words);
}

TEST_CASE("a corrupt or mismatched weight image file is refused with the problem named", "[rl][fixed]") {
  temp_dir dir;
  float_backend fl(float_config(4));
  const std::vector<std::int32_t> words = weight_image_from<C>(fl.learner().online());
  const std::string bytes = weight_image_bytes(words);
  const auto write = [&](const std::string& name, const std::string& content) {
    std::ofstream(dir.path / name, std::ios::binary) << content;
    return dir.path / name;
  };
  const auto refused = [&](const std::filesystem::path& p, const std::string& why) {
    try {
      (void)read_weight_image_file<C>(p);
      FAIL("accepted " << p);
    } catch (const std::runtime_error& e) {
      INFO(e.what());
      CHECK(std::string(e.what()).find(p.string()) != std::string::npos);
      CHECK(std::string(e.what()).find(why) != std::string::npos);
    }
  };
  refused(dir.path / "missing.img", "cannot open");
  refused(dir.path, "is a directory");
  refused(write("odd.img", bytes.substr(0, 7)), "not a whole number of words");
  refused(write("short.img", bytes.substr(0, 400)), "a weight image of this network has");
  refused(write("long.img", bytes + std::string(8, '\0')), "larger than a weight image");
  std::string flipped = bytes;
  flipped[100] ^= 1;
  refused(write("crc.img", flipped), "checksum mismatch");
  std::string magic = bytes;
  magic[0] = 'X';
  refused(write("magic.img", magic), "bad magic");
  // An image of another network shape (the paper's 12 inputs) is refused by layout.
  mlp<float> small(kernel_dims<twelve_inputs>());
  small.init(1);
  std::vector<std::int32_t> other = weight_image_from<twelve_inputs>(small);
  other.resize(words.size(), 0);  // same length, so the layout word is what is checked
  refused(write("layout.img", weight_image_bytes(other)), "another network layout");
}

TEST_CASE("fixed back end with demonstrations and the large-margin loss agrees with the golden float model",
          "[rl][fixed][margin]") {
  fixed_backend<C> fx({0.9f, 13, true});
  transition_batch b = random_batch(32, 17);
  b.expert.assign(32, 0);
  for (std::size_t k = 0; k < 32; k += 2) b.expert[k] = 1;  // half of the batch are demonstrations
  train_options o;
  o.learning_rate = 0.02f;
  o.margin = 0.8f;
  o.margin_weight = 0.5f;
  golden::ddqn_float<float> ref = golden_of(fx);
  const auto gb = golden_batch(b);
  golden::float_hyper<float> h;
  h.lr = as_hyper(o.learning_rate);
  h.momentum = as_hyper(0.9f);
  h.gamma = as_hyper(0.99f);
  h.huber = C::huber_loss;
  h.margin = as_hyper(o.margin);
  h.margin_weight = as_hyper(o.margin_weight);
  for (int step = 0; step < 20; ++step) {
    const train_report rx = fx.train(b, o);
    const auto rg = ref.train_step(gb, h);
    if (step == 0) {
      INFO("fixed loss " << rx.loss << " (margin " << rx.margin_loss << "), float " << rg.loss << " ("
                         << rg.margin_loss << ")");
      REQUIRE(rg.margin_loss > 0.01f);  // the demonstrations are not yet ahead by the margin
      CHECK(rx.margin_loss == Approx(rg.margin_loss).epsilon(1e-3).margin(1e-4));
      CHECK(rx.loss == Approx(rg.loss).epsilon(1e-3).margin(1e-4));
      // The per-transition terms the diagnostics report add up to the kernel's margin loss.
      REQUIRE(fx.margin_terms().size() == 32);
      double sum = 0;
      for (std::size_t k = 0; k < 32; ++k) {
        if (b.expert[k] == 0) CHECK(fx.margin_terms()[k] == 0.0f);
        sum += fx.margin_terms()[k];
      }
      CHECK(o.margin_weight * sum / 32 == Approx(rx.margin_loss).epsilon(1e-4));
    }
  }
  matrix_f q_fixed;
  fx.q_values(b.states, q_fixed);
  double worst = 0;
  for (std::size_t k = 0; k < gb.size(); ++k) {
    const auto& q_ref = ref.online().forward(gb[k].state);
    for (unsigned a = 0; a < n_out; ++a)
      worst = std::max(worst,
                       std::fabs(static_cast<double>(q_fixed(a, static_cast<Eigen::Index>(k)) - q_ref[a])));
  }
  INFO("worst |Q_fixed - Q_float| after 20 margin steps " << worst);
  CHECK(worst < 0.01);
}

TEST_CASE("repeated large-margin steps on a demonstration batch make the expert's action the greedy one",
          "[rl][fixed][margin]") {
  fixed_backend<C> fx({0.9f, 23, true});
  transition_batch b = random_batch(16, 29);
  b.expert.assign(16, 1);
  matrix_f q;
  fx.q_values(b.states, q);
  std::size_t agree_before = 0;
  for (Eigen::Index j = 0; j < q.cols(); ++j) {
    Eigen::Index best = 0;
    q.col(j).maxCoeff(&best);
    agree_before += static_cast<std::uint32_t>(best) == b.actions[static_cast<std::size_t>(j)] ? 1 : 0;
  }
  REQUIRE(agree_before < 16);  // the untrained network does not already drive like the expert
  train_options o;
  o.learning_rate = 0.02f;
  o.margin = 0.8f;
  o.margin_weight = 1.0f;
  train_report r;
  float first_margin = 0;
  for (int step = 0; step < 300; ++step) {
    fx.train(b, o, r);
    if (step == 0) first_margin = r.margin_loss;
  }
  CHECK(first_margin > 0.1f);
  CHECK(r.margin_loss < 0.05f * first_margin);
  fx.q_values(b.states, q);
  for (Eigen::Index j = 0; j < q.cols(); ++j) {
    Eigen::Index best = 0;
    q.col(j).maxCoeff(&best);
    INFO("state " << j);
    CHECK(static_cast<std::uint32_t>(best) == b.actions[static_cast<std::size_t>(j)]);
  }
  // Without expert flags the same options leave no margin term.
  transition_batch plain = b;
  plain.expert.clear();
  CHECK(fx.train(plain, o).margin_loss == 0.0f);
}

TEST_CASE("fixed back end with margin weight 0 trains bit-identically whether or not experts are flagged",
          "[rl][fixed][margin]") {
  fixed_backend<C> flagged({0.9f, 31, true}), plain({0.9f, 31, true});
  transition_batch b = random_batch(24, 37);
  transition_batch with_flags = b;
  with_flags.expert.assign(24, 1);
  train_options o;
  o.learning_rate = 0.02f;
  o.margin = 0.8f;  // margin_weight stays 0
  for (int step = 0; step < 3; ++step) {
    const train_report rf = flagged.train(with_flags, o);
    const train_report rp = plain.train(b, o);
    CHECK(rf.loss == rp.loss);
    CHECK(rf.margin_loss == 0.0f);
  }
  CHECK(flagged.serialize() == plain.serialize());
}
