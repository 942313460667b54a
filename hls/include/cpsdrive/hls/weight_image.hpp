// cpsdrive/hls/weight_image.hpp - the accelerator's weight image: load and store.
//
// Role: the one format in which a trained network enters and leaves the accelerator (and is
// saved by the host). Words are 32-bit:
//   [0] magic 0x51535043 ("CPSQ" little-endian)   [1] layout signature (sizes, widths)
//   [2] number of parameters n                     [3 .. 3+n) master weights, raw bits,
//   [3+n] CRC-32 (IEEE 802.3, reflected) of the     sign-extended, canonical order
//         bytes of words [0 .. 3+n), little-endian   (layer by layer, W row-major, then b)
// Loading validates everything before it changes anything, so a bad image leaves the
// network as it was. Never depends on anything outside hls/.
#pragma once

#include <stdint.h>

#include "cpsdrive/hls/ddqn_status.hpp"
#include "cpsdrive/hls/ddqn_train.hpp"

namespace cpsdrive::hls {

constexpr uint32_t weight_image_magic = 0x51535043u;

template <class C>
constexpr uint32_t weight_image_words() {
  return qnet_dims<C>::n_params() + 4u;
}

// CRC-32 (polynomial 0xEDB88320 reflected, init and final xor 0xFFFFFFFF) of 32-bit words
// taken as little-endian bytes; check value of the bytes "123456789" is 0xCBF43926.
inline uint32_t crc32_update_byte(uint32_t crc, uint8_t byte) {
  crc ^= byte;
CrcBits:
  for (unsigned b = 0; b < 8; ++b) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  return crc;
}
inline uint32_t crc32_update_word(uint32_t crc, uint32_t word) {
CrcBytes:
  for (unsigned k = 0; k < 4; ++k) crc = crc32_update_byte(crc, static_cast<uint8_t>(word >> (8 * k)));
  return crc;
}

template <class C>
uint32_t weight_image_crc(const int32_t image[weight_image_words<C>()]) {
  uint32_t crc = 0xFFFFFFFFu;
CrcWords:
  for (uint32_t k = 0; k + 1 < weight_image_words<C>(); ++k) {
    crc = crc32_update_word(crc, static_cast<uint32_t>(image[k]));
  }
  return crc ^ 0xFFFFFFFFu;
}

// Write `net` as an image; returns the number of words written.
template <class C>
uint32_t store_weight_image(const qnet_tensor<C, typename C::master_t>& net,
                            int32_t image[weight_image_words<C>()]) {
  static_assert(C::master_t::width <= 32, "weight words are 32 bits");
  image[0] = static_cast<int32_t>(weight_image_magic);
  image[1] = static_cast<int32_t>(qnet_dims<C>::layout_signature());
  image[2] = static_cast<int32_t>(qnet_dims<C>::n_params());
  uint32_t k = 3;
  for_each_param(net,
                 [&](const typename C::master_t& w) { image[k++] = static_cast<int32_t>(to_raw_bits(w)); });
  image[k] = static_cast<int32_t>(weight_image_crc<C>(image));
  return weight_image_words<C>();
}

// Check an image of n_words words; DDQN_ST_OK when it can be loaded into this network.
template <class C>
uint32_t check_weight_image(const int32_t* image, uint32_t n_words) {
  using master_t = typename C::master_t;
  constexpr uint32_t n = weight_image_words<C>();
  if (n_words != n) return DDQN_ST_BAD_LENGTH;
  if (static_cast<uint32_t>(image[0]) != weight_image_magic) return DDQN_ST_BAD_MAGIC;
  if (static_cast<uint32_t>(image[1]) != qnet_dims<C>::layout_signature() ||
      static_cast<uint32_t>(image[2]) != qnet_dims<C>::n_params()) {
    return DDQN_ST_BAD_LAYOUT;
  }
  if (weight_image_crc<C>(image) != static_cast<uint32_t>(image[n - 1])) return DDQN_ST_BAD_CHECKSUM;
CheckValues:
  for (uint32_t k = 3; k + 1 < n; ++k) {
    // A valid word is the sign extension of a master_t: it survives a round trip unchanged.
    if (to_raw_bits(from_raw_bits<master_t>(image[k])) != image[k]) return DDQN_ST_BAD_VALUE;
  }
  return DDQN_ST_OK;
}

// Load an image into the online network; the target becomes a copy and the momentum is
// cleared (a fresh start from these weights). Nothing changes unless the image is valid.
template <class C>
uint32_t load_weight_image(ddqn_core<C>& core, const int32_t* image, uint32_t n_words) {
  using master_t = typename C::master_t;
  const uint32_t status = check_weight_image<C>(image, n_words);
  if (status != DDQN_ST_OK) return status;
  uint32_t k = 3;
  for_each_param(core.online_master, [&](master_t& w) { w = from_raw_bits<master_t>(image[k++]); });
  for_each_pair(core.target_master, core.online_master, [](master_t& t, const master_t& o) { t = o; });
  clear(core.velocity);
  ddqn_round_masters(core);
  return DDQN_ST_OK;
}

}  // namespace cpsdrive::hls
