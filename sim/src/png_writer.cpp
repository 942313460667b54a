// cpsdrive::sim PNG files (sim/include/cpsdrive/sim/png_writer.hpp). See docs/sim-render.md.
// Uses libpng's simplified API (png_image_*): it reports errors through png_image::message instead of
// longjmp, so no C++ object ever lives across a setjmp.
#include "cpsdrive/sim/png_writer.hpp"


#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

#include "cpsdrive/base/atomic_file.hpp"

namespace cpsdrive::sim {

namespace {

std::string errno_text(int err) {
  return std::strerror(err);
}

[[noreturn]] void fail(const std::string& what, const std::string& path, const std::string& reason) {
  throw std::runtime_error(what + " '" + path + "': " + reason);
}

}  // namespace

void write_png(const image& img, const std::string& path, png_sync sync) {
  if (img.empty()) fail("write_png: cannot write", path, "the image is empty (0 pixels)");
  base::atomic_file out(path, "write_png");
  std::string reason;
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(img.width());
  png.height = static_cast<png_uint_32>(img.height());
  png.format = PNG_FORMAT_RGB;
  if (!png_image_write_to_stdio(&png, out.get(), 0, img.bytes().data(), img.width() * 3, nullptr)) {
    reason = std::string("libpng: ") + png.message;
  }
  png_image_free(&png);
  out.commit(sync == png_sync::fsync ? base::file_sync::fsync : base::file_sync::none, reason);
}

image read_png(const std::string& path) {
  // fopen first so that a missing or unreadable file reports errno rather than a libpng message.
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) fail("read_png: cannot open", path, errno_text(errno));
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_stdio(&png, f)) {
    const std::string reason = std::string("libpng: ") + png.message;
    png_image_free(&png);
    std::fclose(f);
    fail("read_png: cannot read", path, reason);
  }
  if (png.width > static_cast<png_uint_32>(image_max_side_px) ||
      png.height > static_cast<png_uint_32>(image_max_side_px)) {
    png_image_free(&png);
    std::fclose(f);
    fail("read_png: cannot read", path,
         "image larger than " + std::to_string(image_max_side_px) + " pixels a side");
  }
  png.format = PNG_FORMAT_RGB;
  image out(static_cast<int>(png.width), static_cast<int>(png.height));
  const png_color black{0, 0, 0};
  if (!png_image_finish_read(&png, &black, out.bytes().data(), out.width() * 3, nullptr)) {
    const std::string reason = std::string("libpng: ") + png.message;
    png_image_free(&png);
    std::fclose(f);
    fail("read_png: cannot read", path, reason);
  }
  png_image_free(&png);
  std::fclose(f);
  return out;
}

}  // namespace cpsdrive::sim
