// libFuzzer target: read_static_users on a fuzzed users file; a StaticUsersError is the clear error.

#include "cosim/static_source.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = cosim::fuzz::write_input(data, size, "fuzz.users.csv");
  try {
    (void)cosim::read_static_users(file);
  } catch (const cosim::StaticUsersError&) {
  }
  return 0;
}
