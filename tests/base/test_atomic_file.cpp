// Tests of the atomic output files (base/include/cpsdrive/base/atomic_file.hpp): the target is the old
// file or the whole new one, never half of it, no temp file stays behind (failure, disk full, SIGTERM,
// SIGINT), an existing file keeps its mode, symlinks are followed, devices and FIFOs written in place.
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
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

TEST_CASE("an atomic file in a missing folder fails at once and names what and where", "[atomic_file]") {
  const fs::path target = fs::temp_directory_path() / "cpsdrive-no-such-folder" / "x.csv";
  CHECK_THROWS_WITH(base::atomic_file(target, "demo log"), Catch::Contains("demo log '") &&
                                                               Catch::Contains("x.csv': cannot create") &&
                                                               Catch::Contains("No such file or directory"));
}

TEST_CASE("replacing a file keeps its permission bits", "[atomic_file]") {
  const fs::path dir = fresh_dir("mode");
  const fs::path target = dir / "secret.txt";
  base::write_file_atomically(target, "v1", "test");
  REQUIRE(::chmod(target.c_str(), 0640) == 0);
  base::write_file_atomically(target, "v2", "test");
  struct stat st {};
  REQUIRE(::stat(target.c_str(), &st) == 0);
  CHECK((st.st_mode & 07777) == 0640);
  CHECK(read_all(target) == "v2");
  fs::remove_all(dir);
}

TEST_CASE("a symlink target is followed so the file behind it is replaced and the link stays",
          "[atomic_file]") {
  const fs::path dir = fresh_dir("symlink");
  fs::create_directories(dir / "data");
  const fs::path real = dir / "data" / "log.csv";
  const fs::path link = dir / "latest.csv";
  base::write_file_atomically(real, "old", "test");
  fs::create_symlink(fs::path("data") / "log.csv", link);
  base::write_file_atomically(link, "new", "test");
  CHECK(fs::is_symlink(fs::symlink_status(link)));
  CHECK(read_all(real) == "new");
  CHECK(only_entry_is(dir / "data", real));  // the temp file lived beside the real file, and is gone
  // A dangling link is followed too: the file appears where it points.
  const fs::path dangling = dir / "dangling.csv";
  fs::create_symlink(fs::path("data") / "new.csv", dangling);
  base::write_file_atomically(dangling, "made", "test");
  CHECK(fs::is_symlink(fs::symlink_status(dangling)));
  CHECK(read_all(dir / "data" / "new.csv") == "made");
  fs::remove_all(dir);
}

TEST_CASE("a character device is written in place and stays a device", "[atomic_file]") {
  base::write_file_atomically("/dev/null", "discarded", "test");
  struct stat st {};
  REQUIRE(::stat("/dev/null", &st) == 0);
  CHECK(S_ISCHR(st.st_mode));
  base::atomic_file f("/dev/null", "test");
  CHECK(f.direct());
}

TEST_CASE("a FIFO is written in place and stays a FIFO", "[atomic_file]") {
  const fs::path dir = fresh_dir("fifo");
  const fs::path fifo = dir / "pipe";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  const pid_t reader = ::fork();
  REQUIRE(reader >= 0);
  if (reader == 0) {  // the child reads the pipe and exits 0 only if it got the text
    std::FILE* in = std::fopen(fifo.c_str(), "rb");
    char buf[16] = {};
    const std::size_t n = in != nullptr ? std::fread(buf, 1, sizeof buf - 1, in) : 0;
    ::_exit(n == 5 && std::string(buf) == "hello" ? 0 : 1);
  }
  base::write_file_atomically(fifo, "hello", "test");
  int status = 0;
  REQUIRE(::waitpid(reader, &status, 0) == reader);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  struct stat st {};
  REQUIRE(::stat(fifo.c_str(), &st) == 0);
  CHECK(S_ISFIFO(st.st_mode));
  CHECK(only_entry_is(dir, fifo));
  fs::remove_all(dir);
}

TEST_CASE("a directory as the target is refused before anything is written", "[atomic_file]") {
  const fs::path dir = fresh_dir("isdir");
  CHECK_THROWS_WITH(base::atomic_file(dir, "demo log"), Catch::Contains("': is a directory"));
  CHECK(fs::is_empty(dir));
  fs::remove_all(dir);
}

namespace {

// Runs `body` in a child process and returns its wait status.
template <class Body>
int in_child(Body body) {
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    body();
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

}  // namespace

TEST_CASE("SIGTERM or SIGINT in the middle of a write leaves the old file and no temp file",
          "[atomic_file]") {
  for (const int sig : {SIGTERM, SIGINT}) {
    INFO("signal " << sig);
    const fs::path dir = fresh_dir("signal");
    const fs::path target = dir / "out.csv";
    base::write_file_atomically(target, "old", "test");
    const int status = in_child([&] {
      ::signal(sig, SIG_DFL);  // as in a program that does not handle it
      base::atomic_file f(target, "test");
      std::fputs("half of the new file", f.get());
      std::fflush(f.get());
      ::raise(sig);
    });
    CHECK(WIFSIGNALED(status));  // still ended by the signal, as the parent expects
    CHECK(WTERMSIG(status) == sig);
    CHECK(read_all(target) == "old");
    CHECK(only_entry_is(dir, target));
    fs::remove_all(dir);
  }
}

TEST_CASE("a full disk fails the commit and keeps the old file without a temp file", "[atomic_file]") {
  const fs::path dir = fresh_dir("full");
  const fs::path target = dir / "out.bin";
  base::write_file_atomically(target, "old", "test");
  // RLIMIT_FSIZE makes writes past 4 KiB fail with EFBIG, as a full disk fails them with ENOSPC.
  const int status = in_child([&] {
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{4096, 4096};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    const std::string big(100000, 'x');
    try {
      base::write_file_atomically(target, big, "test");
    } catch (const std::runtime_error& e) {
      ::_exit(std::string(e.what()).find("out.bin': cannot write:") != std::string::npos ? 3 : 4);
    }
    ::_exit(5);
  });
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 3);
  CHECK(read_all(target) == "old");
  CHECK(only_entry_is(dir, target));
  fs::remove_all(dir);
}

TEST_CASE("a symlink loop is refused with its reason", "[atomic_file]") {
  const fs::path dir = fresh_dir("loop");
  fs::create_symlink("b", dir / "a");
  fs::create_symlink("a", dir / "b");
  CHECK_THROWS_WITH(base::atomic_file(dir / "a", "test"),
                    Catch::Contains("too many levels of symbolic links"));
  fs::remove_all(dir);
}
