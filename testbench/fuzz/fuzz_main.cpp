// SPDX-License-Identifier: Apache-2.0
// libFuzzer entry point of one harness, chosen at compile time (LDC_FUZZ_TARGET).
#include <cstdio>
#include <cstdlib>

#include "testbench/fuzz/fuzz_harness.h"

namespace {
const ldc::fuzz::Target& target() {
  static const ldc::fuzz::Target* t = ldc::fuzz::find_target(LDC_FUZZ_TARGET);
  if (!t) {
    std::fprintf(stderr, "no fuzz harness named %s\n", LDC_FUZZ_TARGET);
    std::abort();
  }
  return *t;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  target().run(data, size);
  return 0;
}
