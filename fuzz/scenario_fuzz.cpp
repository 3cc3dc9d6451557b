// libFuzzer target: load_scenario on a fuzzed scenario file. A ScenarioError is the clear error malformed
// input must end in; any other exception escapes and libFuzzer reports it, as it does a crash, a hang or
// a sanitizer report.

#include "cosim/scenario.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = cosim::fuzz::write_input(data, size, "fuzz.toml");
  try {
    (void)cosim::load_scenario(file);
  } catch (const cosim::ScenarioError&) {
  }
  return 0;
}
