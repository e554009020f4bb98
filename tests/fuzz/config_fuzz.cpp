// libFuzzer target for the YAML config loader (io/config.hpp load_config_string, with --set overrides). Build
// with clang: see tests/fuzz/README.md (SHIPNAV_FUZZ). The same entry point is replayed over
// tests/fuzz/corpus/config by tests/io/fuzz_corpus_test.cpp in the normal test suite.
#include <cstdio>
#include <cstdlib>

#include "tests/fuzz/fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string problem = shipnav::fuzz::config_one_input(data, size);
  if (!problem.empty()) {
    std::fprintf(stderr, "invariant violated: %s\n", problem.c_str());
    std::abort();
  }
  return 0;
}
