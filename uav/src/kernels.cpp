#include "uav/kernels.h"

#include "cpu_dispatch.h"

namespace uav {

const char* kernel_isa() { return detail::isa_name(detail::best_isa()); }

std::vector<std::string> kernel_isas_available() {
  std::vector<std::string> names;
  for (const detail::Isa isa : detail::available_isas()) names.emplace_back(detail::isa_name(isa));
  return names;
}

}  // namespace uav
