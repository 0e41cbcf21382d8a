// SPDX-License-Identifier: Apache-2.0
// Replays a corpus through one harness without libFuzzer (any compiler): the seeds and every
// past finding run in ctest (Fuzz.Replay.<target>) so a fixed crash stays fixed.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "host/util/file_util.h"
#include "testbench/fuzz/fuzz_harness.h"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  if (argc != 3) {
    std::fprintf(stderr, "usage: fuzz_replay TARGET CORPUS_DIR\n");
    return 2;
  }
  const ldc::fuzz::Target* target = ldc::fuzz::find_target(argv[1]);
  if (!target) {
    std::fprintf(stderr, "fuzz_replay: no harness named %s\n", argv[1]);
    return 2;
  }
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(argv[2]))
    if (entry.is_regular_file()) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    std::fprintf(stderr, "fuzz_replay: %s holds no corpus files\n", argv[2]);
    return 1;
  }
  for (const fs::path& f : files) {
    const std::vector<std::uint8_t> bytes = ldc::read_file_bytes(f.string());
    std::printf("%s: %s (%zu bytes)\n", target->name, f.filename().c_str(), bytes.size());
    std::fflush(stdout);
    target->run(bytes.data(), bytes.size());
  }
  std::printf("%s: %zu inputs replayed, none crashed\n", target->name, files.size());
  return 0;
}
