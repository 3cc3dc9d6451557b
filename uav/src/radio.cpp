#include "uav/radio.h"

#include "check.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace uav {

void RadioParams::validate() const {
  using namespace detail;
  check_range("radio.carrier_hz", carrier_hz, 0.0, 1e12, true);
  check_range("radio.tx_power_dbm", tx_power_dbm, -30.0, 60.0);
  check_range("radio.bandwidth_hz", bandwidth_hz, 0.0, 1e10, true);
  check_range("radio.noise_dbm", noise_dbm, -200.0, 0.0);
  check_range("radio.pathloss_exponent", pathloss_exponent, 1.0, 6.0);
  check_range("radio.eta_los_db", eta_los_db, 0.0, 100.0);
  check_range("radio.eta_nlos_db", eta_nlos_db, 0.0, 100.0);
  check_range("radio.env_a", env_a, 0.0, 100.0, true);
  check_range("radio.env_b", env_b, 0.0, 10.0, true);
  if (channels < 1 || channels > 1024) fail_param("radio.channels", channels, "must be an integer in [1, 1024]");
  check_range("radio.interference_tolerance", interference_tolerance, 0.0, 0.2);
}

double elevation_deg(double horizontal_m, double altitude_m) {
  return std::atan2(altitude_m, horizontal_m) * 180.0 / std::numbers::pi;
}

double los_probability(double elevation, const RadioParams& radio) {
  return 1.0 / (1.0 + radio.env_a * std::exp(-radio.env_b * (elevation - radio.env_a)));
}

double path_loss_db(double horizontal_m, double altitude_m, const RadioParams& radio) {
  const double distance_m = std::hypot(horizontal_m, altitude_m);
  const double p_los = los_probability(elevation_deg(horizontal_m, altitude_m), radio);
  const double free_space = 4.0 * std::numbers::pi * radio.carrier_hz * distance_m / speed_of_light_mps;
  return 10.0 * radio.pathloss_exponent * std::log10(free_space) + p_los * radio.eta_los_db +
         (1.0 - p_los) * radio.eta_nlos_db;
}

double dbm_to_mw(double dbm) { return std::pow(10.0, dbm / 10.0); }
double mw_to_dbm(double mw) { return 10.0 * std::log10(mw); }

double received_power_mw(double horizontal_m, double altitude_m, const RadioParams& radio) {
  return dbm_to_mw(radio.tx_power_dbm - path_loss_db(horizontal_m, altitude_m, radio));
}

double shannon_rate_mbps(double sinr_linear, double bandwidth_hz) {
  return bandwidth_hz * std::log2(1.0 + sinr_linear) / 1e6;
}

namespace {

double snr_at(double horizontal_m, double altitude_m, const RadioParams& radio) {
  return received_power_mw(horizontal_m, altitude_m, radio) / dbm_to_mw(radio.noise_dbm);
}

}  // namespace

LinkBudget link_budget(const RadioParams& radio, double altitude_m, double comm_range_m,
                       const std::vector<double>& targets_mbps) {
  radio.validate();
  detail::check_positive("uav.altitude_m", altitude_m);
  detail::check_positive("uav.comm_range_m", comm_range_m);
  LinkBudget budget;
  const double best_snr = snr_at(0.0, altitude_m, radio);
  budget.best_snr_db = 10.0 * std::log10(best_snr);
  budget.best_rate_mbps = shannon_rate_mbps(best_snr, radio.bandwidth_hz);
  budget.range_horizontal_m =
      comm_range_m > altitude_m ? std::sqrt(comm_range_m * comm_range_m - altitude_m * altitude_m) : 0.0;
  for (double target : targets_mbps) {
    TargetReach reach;
    reach.target_mbps = target;
    reach.feasible = target <= budget.best_rate_mbps;
    if (reach.feasible) {
      // The rate falls monotonically with horizontal distance (longer path, lower elevation, less
      // line of sight), so bisection finds where it crosses the target.
      auto rate_at = [&](double d) { return shannon_rate_mbps(snr_at(d, altitude_m, radio), radio.bandwidth_hz); };
      double lo = 0.0;
      double hi = altitude_m;
      while (rate_at(hi) >= target && hi < 1e7) hi *= 2.0;
      for (int iteration = 0; iteration < 200 && hi - lo > 1e-9 * std::max(1.0, hi); ++iteration) {
        const double mid = 0.5 * (lo + hi);
        (rate_at(mid) >= target ? lo : hi) = mid;
      }
      reach.max_horizontal_m = std::min(lo, budget.range_horizontal_m);
      reach.limited_by_range = budget.range_horizontal_m < lo;
      if (comm_range_m <= altitude_m) reach.feasible = false;
    }
    budget.targets.push_back(reach);
  }
  return budget;
}

ReceivedPowerTable::ReceivedPowerTable(const RadioParams& radio, double altitude_m, int mantissa_bits)
    : altitude_m_(altitude_m), altitude_sq_m2_(altitude_m * altitude_m), shift_(52 - mantissa_bits) {
  radio.validate();
  detail::check_positive("uav.altitude_m", altitude_m);
  if (mantissa_bits < 4 || mantissa_bits > 16)
    throw std::invalid_argument("ReceivedPowerTable: mantissa_bits must be in [4, 16]");
  // Bins over s = d² from s_0, the power of two at or below H²·2^−48 (d_0 ≤ 2^−24·H), so that every bin
  // lies inside one binade, where s is linear in its bits. Why d² and not H² + d²: P_r bends as
  // sqrt(s) = d directly below the UAV (the elevation angle is 90° − d/H), which bins of H² + d² could not
  // follow (2.5 % off within 0.03·H in a dense-urban environment); bins in d² shrink with d.
  place_mask_ = (std::uint64_t{1} << shift_) - 1;
  double s0 = std::exp2(std::floor(std::log2(altitude_sq_m2_)) - 48.0);
  if (s0 > std::ldexp(altitude_sq_m2_, -48)) s0 *= 0.5;  // log2 rounded up to an integer
  base_bits_ = std::bit_cast<std::uint64_t>(s0);
  floor_sq_m2_ = s0;
  place_scale_ = std::exp2(mantissa_bits);
  const std::size_t table_bins = static_cast<std::size_t>(kBinades) << mantissa_bits;
  cap_sq_m2_ = std::bit_cast<double>(base_bits_ + (static_cast<std::uint64_t>(table_bins - 1) << shift_));
  // P_r at every bin's lower edge s_i (horizontal distance sqrt(s_i)) and at the last bin's upper edge.
  std::vector<double> values(table_bins + 1);
  for (std::size_t i = 0; i <= table_bins; ++i) {
    const double s_i = std::bit_cast<double>(base_bits_ + (static_cast<std::uint64_t>(i) << shift_));
    values[i] = received_power_mw(std::sqrt(s_i), altitude_m, radio);
  }
  samples_.resize(table_bins);
  for (std::size_t i = 0; i < table_bins; ++i) {
    samples_[i] = {values[i], values[i + 1] - values[i]};
    if (!(values[i + 1] <= values[i])) non_increasing_ = false;
  }
  // s is clamped to the last bin's lower edge (t = 0 there): its step is never used.
  samples_[table_bins - 1].step = 0.0;
  if (radio.interference_tolerance > 0.0 && non_increasing_) {
    // box_bounds' envelope (radio.h). Only with the approximation on: the exact sum does not use it.
    const int shift = 52 - envelope_mantissa_bits;
    const auto bins = static_cast<std::size_t>(envelope_binades) << envelope_mantissa_bits;
    double w0 = std::exp2(std::floor(std::log2(altitude_sq_m2_)));
    if (w0 > altitude_sq_m2_) w0 *= 0.5;  // log2 rounded up to an integer: every w must be ≥ w_0
    envelope_base_bits_ = std::bit_cast<std::uint64_t>(w0);
    envelope_cap_w_ = std::bit_cast<double>(envelope_base_bits_ + ((static_cast<std::uint64_t>(bins) - 1) << shift));
    envelope_.resize(bins + 1);
    for (std::size_t i = 0; i < bins; ++i) {
      const double w = std::bit_cast<double>(envelope_base_bits_ + (static_cast<std::uint64_t>(i) << shift));
      envelope_[i] = at_sq(std::max(w - altitude_sq_m2_, 0.0));
    }
    envelope_[bins] = 0.0;
  }
  // The approximate sum's bound (approximate_interference.h) rests on P_r not growing with distance;
  // refuse it here, where the radio is first turned into powers, rather than return unbounded rates.
  if (radio.interference_tolerance > 0.0 && !non_increasing_)
    detail::fail_param("radio.interference_tolerance", radio.interference_tolerance,
                       "needs a received power that does not grow with distance, and with these radio parameters "
                       "it does (η_LoS > η_NLoS); use 0, the exact sum");
}

}  // namespace uav
