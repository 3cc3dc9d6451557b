// libFuzzer target: load_sweep and plan_sweep on a fuzzed sweep file; a SweepError (or a ScenarioError
// of the base scenario it names) is the clear error, anything else is a finding.

#include "cosim/scenario.h"
#include "cosim/sweep.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = cosim::fuzz::write_input(data, size, "fuzz.sweep.toml");
  try {
    const cosim::SweepSpec spec = cosim::load_sweep(file);
    (void)cosim::plan_sweep(spec);
  } catch (const cosim::SweepError&) {
  } catch (const cosim::ScenarioError&) {
  }
  return 0;
}
