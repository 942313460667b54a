// The replay driver of the fuzz targets for builds without libFuzzer (g++, presets default and
// asan): calls LLVMFuzzerTestOneInput once on every file named on the command line, and on every
// regular file of every folder named (not recursive). A failing property aborts; exit 0 otherwise.
// Replays the committed seed corpus and regression inputs as a CTest (label fuzz).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {
bool replay(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "replay: cannot read %s\n", file.string().c_str());
    return false;
  }
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // A copy in its own allocation, so AddressSanitizer sees a read past the end of the input.
  std::vector<std::uint8_t> input(bytes.begin(), bytes.end());
  LLVMFuzzerTestOneInput(input.empty() ? nullptr : input.data(), input.size());
  return true;
}
}  // namespace

int main(int argc, char** argv) {
  std::size_t count = 0;
  for (int i = 1; i < argc; ++i) {
    const std::filesystem::path arg(argv[i]);
    if (std::filesystem::is_directory(arg)) {
      for (const auto& entry : std::filesystem::directory_iterator(arg)) {
        if (!entry.is_regular_file()) continue;
        if (!replay(entry.path())) return 1;
        ++count;
      }
    } else if (std::filesystem::exists(arg)) {
      if (!replay(arg)) return 1;
      ++count;
    }
    // A folder that does not exist (no regression inputs yet) is nothing to replay.
  }
  std::printf("replay: %zu inputs, no property failed\n", count);
  return 0;
}
