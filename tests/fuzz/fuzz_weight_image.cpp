// Fuzz target: the accelerator's weight image loader (hls/weight_image.hpp, default network), as
// the host hands it a file's bytes. Input: byte 0 is the mode, the rest the image as little-endian
// 32-bit words (a trailing partial word is dropped). Mode bit 0 set: the CRC word is recomputed
// before loading, so the fuzzer gets past the checksum to the layout and value checks.
// Properties: no crash or UB; a refused image leaves the network exactly as it was; an accepted
// image stores back into the same words.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "cpsdrive/hls/ddqn_top.hpp"
#include "cpsdrive/hls/weight_image.hpp"
#include "fuzz_check.hpp"

namespace hls = cpsdrive::hls;
using C = hls::top_config;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const bool reseal = (data[0] & 1u) != 0;
  const std::size_t n_words = (size - 1) / 4;
  std::vector<std::int32_t> image(n_words);
  for (std::size_t k = 0; k < n_words; ++k) {
    std::uint32_t w = 0;
    for (unsigned b = 0; b < 4; ++b) w |= static_cast<std::uint32_t>(data[1 + 4 * k + b]) << (8 * b);
    image[k] = static_cast<std::int32_t>(w);
  }
  constexpr std::uint32_t n = hls::weight_image_words<C>();
  if (reseal && n_words == n)
    image[n - 1] = static_cast<std::int32_t>(hls::weight_image_crc<C>(image.data()));

  static hls::ddqn_core<C> core{};  // large: kept out of the stack; reset below on every input
  core = hls::ddqn_core<C>{};
  std::vector<std::int32_t> stored(n), zero(n);
  hls::store_weight_image<C>(core.online_master, zero.data());
  const std::uint32_t status =
      hls::load_weight_image<C>(core, image.data(), static_cast<std::uint32_t>(image.size()));
  if (status != hls::DDQN_ST_OK) {
    hls::store_weight_image<C>(core.online_master, stored.data());
    FUZZ_CHECK(stored == zero);
    hls::store_weight_image<C>(core.target_master, stored.data());
    FUZZ_CHECK(stored == zero);
    return 0;
  }
  FUZZ_CHECK(n_words == n);
  FUZZ_CHECK(hls::store_weight_image<C>(core.online_master, stored.data()) == n);
  FUZZ_CHECK(stored == image);
  return 0;
}
