// cpsdrive::host::rl the accelerator's weight image on the host: float networks converted to it (with
// the conversion error reported), converted back, and the image as a file.
//
// The image format is the kernel's own (hls/include/cpsdrive/hls/weight_image.hpp: magic, layout
// signature, parameter count, the master weights' raw bits in canonical order, CRC-32); the words are
// made and checked by the kernel's store_weight_image / check_weight_image, so the host cannot write an
// image the accelerator would read differently. A file is the words as little-endian bytes, written
// atomically (base/atomic_file.hpp); reading refuses anything the kernel would refuse, naming why.
// Header-only (the network shape is the kernel's compile-time configuration C).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "cpsdrive/base/atomic_file.hpp"
#include "cpsdrive/hls/ddqn_train.hpp"
#include "cpsdrive/hls/weight_image.hpp"
#include "cpsdrive/host/rl/mlp.hpp"

namespace cpsdrive::host::rl {

// How far the fixed-point weights are from the float ones they were converted from.
struct weight_conversion_report {
  std::size_t parameters = 0;
  std::size_t saturated_master = 0;   // |w| beyond the master type's range (clipped)
  std::size_t saturated_forward = 0;  // |w| beyond the 16-bit forward type's range (clipped)
  double max_abs_error_master = 0;    // the image's (training) weights
  double max_abs_error_forward = 0;   // the copies inference uses (master rounded to 16 bits)
  double rms_error_forward = 0;
};

template <class C>
std::vector<unsigned> kernel_dims() {
  return std::vector<unsigned>(C::dims, C::dims + C::n_layers + 1);
}

// The float network's parameters in the kernel's canonical order: layer by layer, W row by row, b.
template <class Scalar>
std::vector<double> canonical_parameters(const mlp<Scalar>& net) {
  std::vector<double> out;
  out.reserve(static_cast<std::size_t>(net.params().size()));
  for (std::size_t l = 0; l < net.n_layers(); ++l) {
    const auto w = net.weights(l);
    for (Eigen::Index o = 0; o < w.rows(); ++o)
      for (Eigen::Index i = 0; i < w.cols(); ++i) out.push_back(static_cast<double>(w(o, i)));
    const auto b = net.bias(l);
    for (Eigen::Index o = 0; o < b.size(); ++o) out.push_back(static_cast<double>(b[o]));
  }
  return out;
}

template <class Scalar>
void set_canonical_parameters(mlp<Scalar>& net, const std::vector<double>& p) {
  std::size_t k = 0;
  for (std::size_t l = 0; l < net.n_layers(); ++l) {
    auto w = net.weights(l);
    for (Eigen::Index o = 0; o < w.rows(); ++o)
      for (Eigen::Index i = 0; i < w.cols(); ++i) w(o, i) = static_cast<Scalar>(p.at(k++));
    auto b = net.bias(l);
    for (Eigen::Index o = 0; o < b.size(); ++o) b[o] = static_cast<Scalar>(p.at(k++));
  }
}

// Float network -> the kernel's master weights (rounded to nearest, saturated, as the master type
// converts), with the conversion error. Throws std::invalid_argument when the shapes differ.
template <class C, class Scalar>
weight_conversion_report to_master_weights(const mlp<Scalar>& net,
                                           hls::qnet_tensor<C, typename C::master_t>& master) {
  using master_t = typename C::master_t;
  using w_t = typename C::w_t;
  if (net.dims() != kernel_dims<C>())
    throw std::invalid_argument("weight image: the float network's layer sizes differ from the kernel's");
  const std::vector<double> p = canonical_parameters(net);
  weight_conversion_report r;
  r.parameters = p.size();
  const double master_max =
      hls::from_raw_bits<master_t>((int64_t(1) << (master_t::width - 1)) - 1).to_double();
  const double forward_max = hls::from_raw_bits<w_t>((int64_t(1) << (w_t::width - 1)) - 1).to_double();
  double sum_sq = 0;
  std::size_t k = 0;
  hls::for_each_param(master, [&](master_t& m) {
    const double x = p[k++];
    m = master_t(x);
    const w_t forward = m;
    const double e_master = std::fabs(m.to_double() - x), e_forward = std::fabs(forward.to_double() - x);
    r.saturated_master += std::fabs(x) > master_max ? 1 : 0;
    r.saturated_forward += std::fabs(x) > forward_max ? 1 : 0;
    r.max_abs_error_master = std::max(r.max_abs_error_master, e_master);
    r.max_abs_error_forward = std::max(r.max_abs_error_forward, e_forward);
    sum_sq += e_forward * e_forward;
  });
  r.rms_error_forward = p.empty() ? 0.0 : std::sqrt(sum_sq / static_cast<double>(p.size()));
  return r;
}

// The kernel's master weights -> a float network of the kernel's shape (exact for float: 28-bit masters
// with 24 fraction bits fit a float's 24-bit significand only up to |w| < 1; the error is < 2^-24 |w|).
template <class C, class Scalar>
void from_master_weights(const hls::qnet_tensor<C, typename C::master_t>& master, mlp<Scalar>& net) {
  if (net.dims() != kernel_dims<C>())
    throw std::invalid_argument("weight image: the float network's layer sizes differ from the kernel's");
  std::vector<double> p;
  hls::for_each_param(master, [&](const typename C::master_t& m) { p.push_back(m.to_double()); });
  set_canonical_parameters(net, p);
}

// A float network as the accelerator's weight image (its words), with the conversion error.
template <class C, class Scalar>
std::vector<std::int32_t> weight_image_from(const mlp<Scalar>& net,
                                            weight_conversion_report* report = nullptr) {
  hls::qnet_tensor<C, typename C::master_t> master{};
  const weight_conversion_report r = to_master_weights<C>(net, master);
  if (report) *report = r;
  std::vector<std::int32_t> words(hls::weight_image_words<C>());
  hls::store_weight_image<C>(master, words.data());
  return words;
}

// Throws std::runtime_error naming `what` and the kernel's reason when the words are not an image this
// kernel configuration would load.
template <class C>
void check_weight_image_words(const std::vector<std::int32_t>& words, const std::string& what) {
  if (words.size() != hls::weight_image_words<C>()) {
    throw std::runtime_error(what + ": " + std::to_string(words.size() * 4) +
                             " bytes, a weight image of this " + "network has " +
                             std::to_string(hls::weight_image_words<C>() * 4));
  }
  const std::uint32_t status =
      hls::check_weight_image<C>(words.data(), static_cast<std::uint32_t>(words.size()));
  if (status != hls::DDQN_ST_OK) throw std::runtime_error(what + ": " + hls::ddqn_status_name(status));
}

// A weight image as a float network of the kernel's shape (validated first).
template <class C, class Scalar>
void weight_image_to(const std::vector<std::int32_t>& words, mlp<Scalar>& net, const std::string& what) {
  check_weight_image_words<C>(words, what);
  hls::ddqn_core<C> core{};
  (void)hls::load_weight_image<C>(core, words.data(), static_cast<std::uint32_t>(words.size()));
  from_master_weights<C>(core.online_master, net);
}

inline std::string weight_image_bytes(const std::vector<std::int32_t>& words) {
  std::string bytes;
  bytes.reserve(words.size() * 4);
  for (const std::int32_t w : words) {
    const auto u = static_cast<std::uint32_t>(w);
    for (int k = 0; k < 4; ++k) bytes.push_back(static_cast<char>((u >> (8 * k)) & 0xffu));
  }
  return bytes;
}

// Writes the image atomically (a reader never sees half an image; an old file survives a failure).
inline void write_weight_image_file(const std::filesystem::path& path,
                                    const std::vector<std::int32_t>& words) {
  base::write_file_atomically(path, weight_image_bytes(words), "weight image");
}

// Reads and validates an image file for kernel configuration C; std::runtime_error names the file and
// the problem (missing, a directory, not whole words, wrong size, magic, layout, CRC, a bad word).
template <class C>
std::vector<std::int32_t> read_weight_image_file(const std::filesystem::path& path) {
  const std::string what = "weight image '" + path.string() + "'";
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw std::runtime_error(what + ": is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(what + ": cannot open");
  // One byte more than an image can be: a larger file is refused without reading it all.
  const std::size_t limit = hls::weight_image_words<C>() * 4 + 1;
  std::string bytes(limit, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(limit));
  if (in.bad()) throw std::runtime_error(what + ": read error");
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  if (bytes.size() == limit) {
    throw std::runtime_error(what + ": larger than a weight image of this network (" +
                             std::to_string(limit - 1) + " bytes)");
  }
  if (bytes.size() % 4 != 0)
    throw std::runtime_error(what + ": " + std::to_string(bytes.size()) +
                             " bytes is not a whole number of words");
  std::vector<std::int32_t> words(bytes.size() / 4);
  for (std::size_t k = 0; k < words.size(); ++k) {
    std::uint32_t u = 0;
    for (int b = 0; b < 4; ++b)
      u |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[4 * k + b])) << (8 * b);
    words[k] = static_cast<std::int32_t>(u);
  }
  check_weight_image_words<C>(words, what);
  return words;
}

}  // namespace cpsdrive::host::rl
