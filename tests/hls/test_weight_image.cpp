// The accelerator's weight image: round trip, and every kind of bad image refused with its
// own status while the loaded network stays as it was.
#include <catch2/catch.hpp>
#include <cstring>
#include <vector>

#include "cpsdrive/golden/fixed_bridge.hpp"
#include "cpsdrive/hls/weight_image.hpp"
#include "kernel_test_configs.hpp"

using namespace cpsdrive;
using C = hls::qnet_default_config;

namespace {
std::vector<std::int32_t> image_of(const hls::ddqn_core<C>& core) {
  std::vector<std::int32_t> img(hls::weight_image_words<C>());
  hls::store_weight_image<C>(core.online_master, img.data());
  return img;
}
void reseal(std::vector<std::int32_t>& img) {  // recompute the CRC after an edit
  img.back() = static_cast<std::int32_t>(hls::weight_image_crc<C>(img.data()));
}
bool same(const hls::qnet_params<C>& a, const hls::qnet_params<C>& b) {
  bool eq = true;
  hls::for_each_pair(a, b, [&](const C::w_t& x, const C::w_t& y) { eq = eq && x == y; });
  return eq;
}
}  // namespace

TEST_CASE("CRC-32 of the weight image is the IEEE 802.3 CRC (check value of \"123456789\")",
          "[hls][weights]") {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (const char* p = "123456789"; *p; ++p) crc = hls::crc32_update_byte(crc, static_cast<std::uint8_t>(*p));
  CHECK((crc ^ 0xFFFFFFFFu) == 0xCBF43926u);
}

TEST_CASE("a stored weight image loads back to identical weights, target and cleared momentum",
          "[hls][weights]") {
  hls::ddqn_core<C> src{};
  golden::init_core<C>(src, 5);
  hls::layer<2>(src.online_master).w[1][1] = 0.1234567;  // a master value finer than w_t
  auto img = image_of(src);
  CHECK(img.size() == 1897u + 4u);
  CHECK(static_cast<std::uint32_t>(img[0]) == 0x51535043u);
  CHECK(static_cast<std::uint32_t>(img[2]) == 1897u);

  hls::ddqn_core<C> dst{};
  hls::layer<1>(dst.velocity).w[3][3] = 0.5;
  REQUIRE(hls::load_weight_image<C>(dst, img.data(), static_cast<std::uint32_t>(img.size())) ==
          hls::DDQN_ST_OK);
  CHECK(hls::layer<2>(dst.online_master).w[1][1] == hls::layer<2>(src.online_master).w[1][1]);
  CHECK(hls::layer<2>(dst.online).w[1][1] == C::w_t(hls::layer<2>(src.online_master).w[1][1]));
  CHECK(same(dst.target, dst.online));
  CHECK(hls::layer<1>(dst.velocity).w[3][3].to_double() == 0.0);
  std::vector<std::int32_t> again(img.size());
  hls::store_weight_image<C>(dst.online_master, again.data());
  CHECK(again == img);
}

TEST_CASE("bad weight images are refused with a status naming the problem, and change nothing",
          "[hls][weights][bad-input]") {
  hls::ddqn_core<C> acc{};
  golden::init_core<C>(acc, 1);
  const hls::ddqn_core<C> before = acc;
  hls::ddqn_core<C> other{};
  golden::init_core<C>(other, 2);
  const auto good = image_of(other);
  const auto n = static_cast<std::uint32_t>(good.size());

  SECTION("wrong length") {
    CHECK(hls::load_weight_image<C>(acc, good.data(), n - 1) == hls::DDQN_ST_BAD_LENGTH);
    std::vector<std::int32_t> longer = good;
    longer.push_back(0);
    CHECK(hls::load_weight_image<C>(acc, longer.data(), n + 1) == hls::DDQN_ST_BAD_LENGTH);
  }
  SECTION("bad magic") {
    auto img = good;
    img[0] = 0x12345678;
    reseal(img);
    CHECK(hls::load_weight_image<C>(acc, img.data(), n) == hls::DDQN_ST_BAD_MAGIC);
  }
  SECTION("image of another network layout") {
    using S = test::small_mlp_config;
    static_assert(hls::qnet_dims<S>::layout_signature() != hls::qnet_dims<C>::layout_signature());
    auto img = good;
    img[1] = static_cast<std::int32_t>(hls::qnet_dims<S>::layout_signature());
    reseal(img);
    CHECK(hls::load_weight_image<C>(acc, img.data(), n) == hls::DDQN_ST_BAD_LAYOUT);
  }
  SECTION("one flipped bit") {
    auto img = good;
    img[100] ^= 0x10;
    CHECK(hls::load_weight_image<C>(acc, img.data(), n) == hls::DDQN_ST_BAD_CHECKSUM);
  }
  SECTION("a word wider than the weight type") {
    auto img = good;
    img[100] = 1 << 28;  // master_t is 28 bits: this is not the sign extension of any weight
    reseal(img);
    CHECK(hls::load_weight_image<C>(acc, img.data(), n) == hls::DDQN_ST_BAD_VALUE);
  }
  CHECK(same(acc.online, before.online));
  CHECK(same(acc.target, before.target));
  bool masters_kept = true;
  hls::for_each_pair(
      acc.online_master, before.online_master,
      [&](const C::master_t& x, const C::master_t& y) { masters_kept = masters_kept && x == y; });
  CHECK(masters_kept);
  CHECK(hls::ddqn_status_name(hls::DDQN_ST_BAD_CHECKSUM) == std::string("weight image checksum mismatch"));
}
