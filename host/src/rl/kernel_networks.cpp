#include "cpsdrive/host/rl/kernel_networks.hpp"

#include <stdexcept>

#include "cpsdrive/host/rl/fixed_backend.hpp"
#include "cpsdrive/host/rl/float_backend.hpp"
#include "cpsdrive/host/rl/weight_image_io.hpp"

namespace cpsdrive::host::rl {

namespace {

template <class C>
float_backend_config float_config(const network_options& o) {
  float_backend_config c;
  c.n_inputs = C::dims[0];
  c.n_actions = C::dims[C::n_layers];
  c.hidden.assign(C::dims + 1, C::dims + C::n_layers);
  c.optimizer.kind = o.adam ? optimizer_kind::adam : optimizer_kind::sgd_momentum;
  c.optimizer.momentum = o.momentum;
  c.seed = o.seed;
  // Train inside the accelerator's forward weight range, so the weight image holds this very network.
  using w_t = typename C::w_t;
  c.weight_limit = hls::from_raw_bits<w_t>((std::int64_t(1) << (w_t::width - 1)) - 1).to_double();
  return c;
}

template <class C>
std::unique_ptr<q_backend> make_of(const network_options& o) {
  if (o.backend == backend_kind::fixed_kernel)
    return std::make_unique<fixed_backend<C>>(
        fixed_backend_config{static_cast<float>(o.momentum), o.seed, true});
  return std::make_unique<float_backend>(float_config<C>(o));
}

template <class C>
std::vector<std::int32_t> image_of(q_backend& b, const network_options& o, double* max_error) {
  if (o.backend == backend_kind::fixed_kernel) {
    if (max_error) *max_error = 0.0;  // the kernel's own weights: nothing converted
    return dynamic_cast<fixed_backend<C>&>(b).weight_image();
  }
  weight_conversion_report r;
  auto words = weight_image_from<C>(dynamic_cast<float_backend&>(b).learner().online(), &r);
  if (max_error) *max_error = r.max_abs_error_forward;
  return words;
}

template <class C>
std::unique_ptr<q_backend> from_image_of(const network_options& o, const std::vector<std::int32_t>& words,
                                         const std::string& what) {
  check_weight_image_words<C>(words, what);
  std::unique_ptr<q_backend> b = make_of<C>(o);
  if (o.backend == backend_kind::fixed_kernel) {
    dynamic_cast<fixed_backend<C>&>(*b).load_weight_image(words);
  } else {
    auto& learner = dynamic_cast<float_backend&>(*b).learner();
    weight_image_to<C>(words, learner.online(), what);
    learner.target().params() = learner.online().params();
  }
  return b;
}

}  // namespace

unsigned network_inputs(kernel_network n) {
  return n == kernel_network::paper_12 ? hls::qnet_paper12_config::dims[0]
                                       : hls::qnet_default_config::dims[0];
}

std::string network_name(kernel_network n) {
  return n == kernel_network::paper_12 ? "12-32-32-9" : "16-32-32-9";
}

std::unique_ptr<q_backend> make_network(const network_options& o) {
  return o.network == kernel_network::paper_12 ? make_of<hls::qnet_paper12_config>(o)
                                               : make_of<hls::qnet_default_config>(o);
}

std::vector<std::int32_t> network_weight_image(q_backend& b, const network_options& o, double* max_error) {
  return o.network == kernel_network::paper_12 ? image_of<hls::qnet_paper12_config>(b, o, max_error)
                                               : image_of<hls::qnet_default_config>(b, o, max_error);
}

std::unique_ptr<q_backend> network_from_image(const network_options& o,
                                              const std::vector<std::int32_t>& words,
                                              const std::string& what) {
  return o.network == kernel_network::paper_12 ? from_image_of<hls::qnet_paper12_config>(o, words, what)
                                               : from_image_of<hls::qnet_default_config>(o, words, what);
}

std::vector<std::int32_t> read_network_image(kernel_network n, const std::string& path) {
  return n == kernel_network::paper_12 ? read_weight_image_file<hls::qnet_paper12_config>(path)
                                       : read_weight_image_file<hls::qnet_default_config>(path);
}

std::uint32_t greedy_policy::act(const float* observation) {
  for (Eigen::Index i = 0; i < s_.rows(); ++i) s_(i, 0) = observation[i];
  backend_.q_values(s_, q_);
  Eigen::Index best = 0;
  for (Eigen::Index k = 1; k < q_.rows(); ++k) best = q_(k, 0) > q_(best, 0) ? k : best;
  return static_cast<std::uint32_t>(best);
}

}  // namespace cpsdrive::host::rl
