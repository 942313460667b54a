// cpsdrive::host::rl little binary writer and checked reader for checkpoints: fixed-width values in the
// machine's byte order (checkpoints are resumed on the machine that wrote them), a tag and format
// version up front and an FNV-1a 64 checksum at the end, so a truncated or corrupted state is refused
// with a message naming what is wrong, never half loaded. Header-only; the C++ library only.
#pragma once

#include <cstdint>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace cpsdrive::host::rl {

inline std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = 0xCBF29CE484222325ULL;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001B3ULL;
  }
  return h;
}

class byte_writer {
 public:
  // Starts a blob of kind `tag` (8 characters at most) and format `version`.
  byte_writer(std::string_view tag, std::uint32_t version) {
    char t[8] = {};
    std::memcpy(t, tag.data(), tag.size() < 8 ? tag.size() : 8);
    out_.append(t, 8);
    put(version);
  }
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <class T>
  void put_array(const T* p, std::size_t n) {
    static_assert(std::is_trivially_copyable_v<T>);
    put(static_cast<std::uint64_t>(n));
    out_.append(reinterpret_cast<const char*>(p), n * sizeof(T));
  }
  // A text or a nested blob, as its length and bytes (byte_reader::get_text reads it back).
  void put_text(std::string_view text) { put_array(text.data(), text.size()); }
  // The blob with its checksum appended.
  std::string finish() {
    put(fnv1a64(out_));
    return std::move(out_);
  }

 private:
  std::string out_;
};

class byte_reader {
 public:
  // Checks the checksum, the tag and the version; throws std::runtime_error "<what>: <problem>".
  byte_reader(std::string_view bytes, std::string_view tag, std::uint32_t version, std::string what)
      : what_(std::move(what)) {
    if (bytes.size() < 8 + sizeof(std::uint32_t) + sizeof(std::uint64_t))
      fail("truncated (too short for a header)");
    std::uint64_t sum = 0;
    std::memcpy(&sum, bytes.data() + bytes.size() - sizeof sum, sizeof sum);
    data_ = bytes.substr(0, bytes.size() - sizeof sum);
    char t[8] = {};
    std::memcpy(t, tag.data(), tag.size() < 8 ? tag.size() : 8);
    if (std::memcmp(data_.data(), t, 8) != 0) fail("not a " + std::string(tag) + " state (wrong tag)");
    if (fnv1a64(data_) != sum) fail("checksum mismatch (corrupt or truncated)");
    pos_ = 8;
    const auto v = get<std::uint32_t>("format version");
    if (v != version) fail("format version " + std::to_string(v) + ", expected " + std::to_string(version));
  }
  template <class T>
  T get(std::string_view field) {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    need(sizeof v, field);
    std::memcpy(&v, data_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return v;
  }
  // An array written by put_array whose length must be `n`.
  template <class T>
  void get_array(T* p, std::size_t n, std::string_view field) {
    const auto len = get<std::uint64_t>(field);
    if (len != n) {
      fail(std::string(field) + " has " + std::to_string(len) + " values, expected " + std::to_string(n));
    }
    need(n * sizeof(T), field);
    std::memcpy(p, data_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
  }
  // An array written by put_array of any length up to max_n.
  template <class T>
  std::vector<T> get_vector(std::size_t max_n, std::string_view field) {
    const auto len = get<std::uint64_t>(field);
    if (len > max_n)
      fail(std::string(field) + " has " + std::to_string(len) + " values, at most " + std::to_string(max_n));
    // The bytes must be there before anything is allocated: a corrupt length may not cost gigabytes.
    if (len > (data_.size() - pos_) / sizeof(T)) fail("truncated while reading " + std::string(field));
    std::vector<T> v(static_cast<std::size_t>(len));
    if (!v.empty()) std::memcpy(v.data(), data_.data() + pos_, v.size() * sizeof(T));
    pos_ += v.size() * sizeof(T);
    return v;
  }
  // A text written by put_text, of at most max_bytes.
  std::string get_text(std::string_view field, std::size_t max_bytes = std::size_t{1} << 40) {
    const std::vector<char> v = get_vector<char>(max_bytes, field);
    return {v.begin(), v.end()};
  }
  void expect(bool ok, const std::string& problem) const {
    if (!ok) fail(problem);
  }
  void finish() const {
    if (pos_ != data_.size()) fail(std::to_string(data_.size() - pos_) + " unexpected trailing bytes");
  }

 private:
  void need(std::size_t n, std::string_view field) const {
    if (data_.size() - pos_ < n) fail("truncated while reading " + std::string(field));
  }
  [[noreturn]] void fail(const std::string& problem) const {
    throw std::runtime_error(what_ + ": " + problem);
  }

  std::string_view data_;
  std::size_t pos_ = 0;
  std::string what_;
};

// For a checkpoint refused because it was written with other settings: "the checkpoint has 'X', this
// run 'Y'" for the first line where the two settings texts differ ('nothing' past the end of one).
inline std::string first_setting_difference(const std::string& saved, const std::string& mine) {
  std::istringstream a(saved), b(mine);
  std::string la, lb;
  for (;;) {
    const bool ga = static_cast<bool>(std::getline(a, la)), gb = static_cast<bool>(std::getline(b, lb));
    if (!ga && !gb) return "the settings differ";
    if (la != lb || ga != gb) {
      return "the checkpoint has " + (ga ? "'" + la + "'" : std::string("nothing")) + ", this run " +
             (gb ? "'" + lb + "'" : std::string("nothing"));
    }
  }
}

}  // namespace cpsdrive::host::rl
