// Tests of the atomic output files (base/include/cpsdrive/base/atomic_file.hpp): the target is the old
// file or the whole new one, never half of it, and no temp file stays behind.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include <catch2/catch.hpp>

#include "cpsdrive/base/atomic_file.hpp"

namespace base = cpsdrive::base;
namespace fs = std::filesystem;

namespace {

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("cpsdrive-base-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

bool only_entry_is(const fs::path& dir, const fs::path& file) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    ++n;
    if (e.path() != file) return false;
  }
  return n == 1;
}

}  // namespace

TEST_CASE("a committed atomic file replaces the target whole and leaves no temp file", "[atomic_file]") {
  const fs::path dir = fresh_dir("commit");
  const fs::path target = dir / "out.txt";
  base::write_file_atomically(target, "old content\n", "test");
  base::write_file_atomically(target, "new", "test", base::file_sync::fsync);
  CHECK(read_all(target) == "new");
  CHECK(only_entry_is(dir, target));
  fs::remove_all(dir);
}

TEST_CASE("an abandoned atomic file keeps the old target and removes its temp file", "[atomic_file]") {
  const fs::path dir = fresh_dir("abandon");
  const fs::path target = dir / "out.txt";
  base::write_file_atomically(target, "old", "test");
  {
    base::atomic_file f(target, "test");
    std::fputs("half of the new", f.get());
  }  // no commit: as when an exception leaves the writer
  CHECK(read_all(target) == "old");
  CHECK(only_entry_is(dir, target));
  {
    base::atomic_file f(target, "test");
    std::fputs("refused", f.get());
    CHECK_THROWS_WITH(f.commit(base::file_sync::none, "encoder failed"),
                      Catch::Contains("out.txt': cannot write: encoder failed"));
  }
  CHECK(read_all(target) == "old");
  CHECK(only_entry_is(dir, target));
  fs::remove_all(dir);
}

TEST_CASE("an atomic file in a missing folder fails at once, naming what and where", "[atomic_file]") {
  const fs::path target = fs::temp_directory_path() / "cpsdrive-no-such-folder" / "x.csv";
  CHECK_THROWS_WITH(base::atomic_file(target, "demo log"),
                    Catch::Contains("demo log '") && Catch::Contains("x.csv': cannot create") &&
                        Catch::Contains("No such file or directory"));
}
