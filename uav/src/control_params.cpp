#include "uav/control_params.h"

#include "check.h"

#include <stdexcept>
#include <string>

namespace uav {

Reading parse_reading(std::string_view text) {
  if (text == "paper") return Reading::paper;
  if (text == "robust") return Reading::robust;
  if (text == "proactive") return Reading::proactive;
  if (text == "constrained") return Reading::constrained;
  throw std::invalid_argument("control.reading = \"" + std::string(text) +
                              "\": must be \"paper\" (the printed equations), \"robust\" (the project's departures), "
                              "\"proactive\" (robust, anticipating the crowd) or \"constrained\" (robust, holding the "
                              "paper's separation and backhaul constraints)");
}

const char* to_string(Reading reading) {
  switch (reading) {
    case Reading::paper: return "paper";
    case Reading::robust: return "robust";
    case Reading::proactive: return "proactive";
    case Reading::constrained: return "constrained";
  }
  return "paper";
}

AnticipationPredictor parse_anticipation_predictor(std::string_view text) {
  if (text == "plan") return AnticipationPredictor::plan;
  if (text == "velocity") return AnticipationPredictor::velocity;
  throw std::invalid_argument("control.anticipation_predictor = \"" + std::string(text) +
                              "\": must be \"plan\" (the source's plan: SUMO's remaining walk) or \"velocity\" "
                              "(each person's recent velocity)");
}

const char* to_string(AnticipationPredictor predictor) {
  return predictor == AnticipationPredictor::velocity ? "velocity" : "plan";
}

void ControlParams::validate() const {
  using namespace detail;
  check_range("control.epsilon", epsilon, 0.0, 1.0, true);
  check_positive("control.a", a);
  check_positive("control.b", b);
  if (a > b) fail_param("control.a", a, "must be <= control.b = " + std::to_string(b) + " (φ must be repulsive below d)");
  check_range("control.bump_h", bump_h, 0.0, 0.999999, true);
  check_range("control.c1", c1, 0.0, 1e6);
  check_range("control.separation_barrier_mps2", separation_barrier_mps2, 0.0, 1e6);
  check_range("control.lattice_range_m", lattice_range_m, 0.0, 1e5);
  check_range("control.anticipation_s", anticipation_s, 0.0, 120.0);
  check_range("control.backhaul_margin_m", backhaul_margin_m, 0.0, 1e5);
}

}  // namespace uav
