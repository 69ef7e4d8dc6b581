// Replays a fuzz target's committed corpus without libFuzzer, so that the
// default (GCC, no sanitizer) build compiles every fuzz target and the
// ordinary test run feeds it each input the fuzzers kept (crashes found once
// stay found). Usage: fuzz_<target>_replay <corpus folder or file>...
// An input that throws out of the target or crashes fails the test; the
// sanitizer build (scripts/sanitize.sh) still runs the real fuzzers.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  std::vector<fs::path> inputs;
  for (int a = 1; a < argc; ++a) {
    if (fs::is_directory(argv[a])) {
      for (const auto& entry : fs::directory_iterator(argv[a]))
        if (entry.is_regular_file()) inputs.push_back(entry.path());
    } else if (fs::is_regular_file(argv[a])) {
      inputs.emplace_back(argv[a]);
    } else {
      std::fprintf(stderr, "fuzz replay: %s: no such corpus file or folder\n", argv[a]);
      return 2;
    }
  }
  if (inputs.empty()) {
    std::fprintf(stderr, "fuzz replay: no inputs\n");
    return 2;
  }
  std::sort(inputs.begin(), inputs.end());  // a fixed order, so a failure names the same input each time
  for (const fs::path& p : inputs) {
    std::ifstream in(p, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    try {
      LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    } catch (...) {
      std::fprintf(stderr, "fuzz replay: %s: an exception left the target\n", p.string().c_str());
      return 1;
    }
  }
  std::printf("fuzz replay: %zu inputs, none failed\n", inputs.size());
  return 0;
}
