#pragma once
/// @file radio.h
/// Air-to-ground radio: Al-Hourani path loss, received power, SINR and Shannon rate, the link budget,
/// and the tabulated received power used on the hot path.
///
/// Geometry: a UAV at altitude H [m] and a ground user at horizontal distance d [m] are D = sqrt(H²+d²)
/// apart; the elevation angle is θ = atan(H/d) in degrees (90° straight below the UAV).

#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

namespace uav {

namespace detail {
struct ReceivedPowerKernels;  // sum_at's and box_bounds' loops, one build per instruction set
}

/// Radio parameters (the paper's Table 1 as defaults). Every field: unit, valid range.
struct RadioParams {
  double carrier_hz = 2.0e9;       ///< f_c [Hz], (0, 1e12).
  double tx_power_dbm = 37.0;      ///< P_t, UAV transmit power [dBm], finite, [-30, 60].
  double bandwidth_hz = 15.0e6;    ///< B, per-channel bandwidth [Hz], (0, 1e10].
  double noise_dbm = -80.0;        ///< σ², noise power [dBm], finite, [-200, 0].
  double pathloss_exponent = 2.0;  ///< δ, path-loss exponent [-], [1, 6]; the paper gives none: 2 = free space.
  double eta_los_db = 0.1;         ///< η_LoS, mean excess loss in line of sight [dB], [0, 100].
  double eta_nlos_db = 21.0;       ///< η_NLoS, mean excess loss without line of sight [dB], [0, 100].
  double env_a = 4.88;             ///< a, Al-Hourani environment constant [-], (0, 100].
  double env_b = 0.43;             ///< b, Al-Hourani environment constant [1/deg], (0, 10].
  int channels = 8;                ///< K, orthogonal channels [-], [1, 1024]; 0 is the default channel. Table 1
                                   ///< gives none; the paper's crowd experiment switches 7 UAVs, so K ≥ 8.
  double interference_tolerance = 0.0;  ///< ε, relative error allowed in each user's interference sum [-],
                                        ///< [0, 0.2]; 0 = the exact sum (the paper). Not the paper's: an
                                        ///< approximation for city scale (approximate_interference.h), off by
                                        ///< default; every rate is then within ε/(1 − ε) of the exact one.

  /// Throws std::invalid_argument naming the field ("radio.<field>") when out of range or not finite.
  void validate() const;
};

/// Elevation angle θ [deg] of a UAV at `altitude_m` seen from a user `horizontal_m` away.
[[nodiscard]] double elevation_deg(double horizontal_m, double altitude_m);

/// P_LoS(θ) = 1 / (1 + a·exp(−b(θ − a))), θ in degrees (Al-Hourani et al. 2014).
/// The paper prints exp(−ξ·180/π·φ − ϑ), a typo of this standard form (docs/model.md).
[[nodiscard]] double los_probability(double elevation_deg, const RadioParams& radio);

/// PL = 10·log10((4π f_c D / c)^δ) + P_LoS·η_LoS + (1 − P_LoS)·η_NLoS [dB].
[[nodiscard]] double path_loss_db(double horizontal_m, double altitude_m, const RadioParams& radio);

/// P_r = P_t / 10^(PL/10) [mW].
[[nodiscard]] double received_power_mw(double horizontal_m, double altitude_m, const RadioParams& radio);

/// 10^(dbm/10) [mW].
[[nodiscard]] double dbm_to_mw(double dbm);
/// 10·log10(mw) [dBm].
[[nodiscard]] double mw_to_dbm(double mw);

/// Shannon rate B·log2(1 + SINR) [Mbps] for a linear SINR ≥ 0.
[[nodiscard]] double shannon_rate_mbps(double sinr_linear, double bandwidth_hz);

/// Speed of light [m/s].
inline constexpr double speed_of_light_mps = 299'792'458.0;

/// What one class target needs of the geometry.
struct TargetReach {
  double target_mbps = 0.0;         ///< The target [Mbps].
  bool feasible = false;            ///< Reachable anywhere (directly under a UAV, no interference).
  double max_horizontal_m = 0.0;    ///< Largest horizontal distance at which the target is met without
                                    ///< interference, capped by the communication range; 0 if infeasible.
  bool limited_by_range = false;    ///< The cap is the communication range, not the radio.
};

/// The best any user can get, and how far each target reaches, for a parameter set.
struct LinkBudget {
  double best_snr_db = 0.0;          ///< SNR directly under a UAV, no interference [dB].
  double best_rate_mbps = 0.0;       ///< Shannon rate at that SNR [Mbps].
  double range_horizontal_m = 0.0;   ///< sqrt(r² − H²): horizontal reach of the communication range [m].
  std::vector<TargetReach> targets;  ///< One entry per requested target, in order.
};

/// Link budget at `altitude_m` with communication range `comm_range_m` (3-D) for each target [Mbps].
[[nodiscard]] LinkBudget link_budget(const RadioParams& radio, double altitude_m, double comm_range_m,
                                     const std::vector<double>& targets_mbps);

/// Received power as a function of horizontal distance, tabulated for the O(users × UAVs) loops.
///
/// Why: P_r depends on (H, d) only through u = sin θ = H / sqrt(H² + d²), since D^−δ = (u/H)^δ and P_LoS
/// is a function of θ. So P_r = P_t·(c/4πf_c)^δ·H^−δ · F(u) with F(u) = u^δ·10^(−η(u)/10), smooth on
/// [0, 1]. A uniform table of F over u replaces log10/exp/pow per pair by one square root, one division
/// and a lerp; its relative error against received_power_mw is below 1e-5 up to 30·H horizontally and
/// below 1e-4 up to 100·H (tested). Sampling in sin θ
/// rather than sin²θ keeps enough samples at the low elevations where line of sight is lost.
class ReceivedPowerTable {
 public:
  /// Tabulates P_r for `radio` at `altitude_m` [m] over `intervals` (≥ 16) steps of u. Throws
  /// std::invalid_argument naming radio.interference_tolerance when that is on (> 0) and the table is not
  /// non_increasing_in_distance(): its error bound would not hold.
  ReceivedPowerTable(const RadioParams& radio, double altitude_m, int intervals = 16384);

  /// P_r [mW] at squared horizontal distance `horizontal_sq_m2` [m²].
  [[nodiscard]] double at_sq(double horizontal_sq_m2) const {
    const double x = altitude_m_ / std::sqrt(altitude_sq_m2_ + horizontal_sq_m2) * static_cast<double>(intervals_);
    return lerp(x);
  }

  /// Σ_j P_r [mW] from the `count` transmitters at (`xs[j]`, `ys[j]`) [m] to a receiver at (x, y) [m],
  /// summed in j order: the same terms, and the same bits, as adding at_sq(dx² + dy²) for j = 0, 1, ….
  /// Why: the interference sum is the O(users × UAVs) hot loop. The square roots and divisions of a
  /// block of transmitters run first as a branch-free loop over structure-of-arrays data, which the
  /// compiler vectorises (2 lanes with SSE2; 4 with AVX2, which the loop uses when the CPU has it, with the
  /// same bits: uav/src/cpu_dispatch.h); the table lookups and the sum follow. No allocation.
  [[nodiscard]] double sum_at(const double* xs, const double* ys, std::size_t count, double x, double y) const;

  /// Bounds for the approximate interference sum (approximate_interference.h), available when the table
  /// was built with radio.interference_tolerance > 0 (has_bounds()). For each of the `count`
  /// transmitters at (`xs[j]`, `ys[j]`) [m] and the box [x0, x1] × [y0, y1] [m]: hi[j] ≥ at_sq(ρ²) ≥ lo[j]
  /// [mW] for every receiver in the box at horizontal distance ρ (to a relative 1e-15, the rounding of a
  /// look-up where two samples meet). Why: the bounds come from a monotone envelope of at_sq indexed by the
  /// bits of w = H² + ρ², for the box's least and greatest ρ, so that a bound costs no square root and
  /// no division (at_sq costs one of each): they are at most 2^−10 in w (≲ 0.4 % in P) looser than
  /// at_sq at those distances. Vectorised as sum_at; no allocation.
  void box_bounds(const double* xs, const double* ys, std::size_t count, double x0, double x1, double y0, double y1,
                  double* hi, double* lo) const;
  [[nodiscard]] bool has_bounds() const { return !envelope_.empty(); }

  [[nodiscard]] double altitude_m() const { return altitude_m_; }

  /// True when the samples never decrease with u, so that at_sq never increases with the distance
  /// (beyond a rounding of one ulp where two samples meet). It holds whenever η_NLoS ≥ η_LoS (F(u) is
  /// then a product of non-decreasing factors) and may fail otherwise. Why: the approximate interference
  /// sum bounds a cell's received powers by those at its nearest and farthest points, which needs it.
  [[nodiscard]] bool non_increasing_in_distance() const { return non_increasing_; }

 private:
  friend struct detail::ReceivedPowerKernels;

  // The table at x = u·intervals ∈ [0, intervals]: v[i] + t·(v[i+1] − v[i]), t = x − i.
  [[nodiscard]] double lerp(double x) const {
    int i = static_cast<int>(x);
    if (i >= intervals_) i = intervals_ - 1;
    const double t = x - static_cast<double>(i);
    const Sample& s = samples_[static_cast<std::size_t>(i)];
    return s.value + t * s.step;
  }

  struct Sample {
    double value;  // P_r [mW] at u = sin θ = i / intervals
    double step;   // value at i + 1 minus value at i [mW] (one cache line holds both)
  };
  double altitude_m_;
  double altitude_sq_m2_;
  int intervals_;
  bool non_increasing_ = true;
  std::vector<Sample> samples_;  // i = 0..intervals − 1

  // The envelope of box_bounds: bins of w = H² + ρ² [m²] from w_0, the power of two at or below H², to
  // w_0·2^envelope_binades, each 2^−envelope_mantissa_bits of its binade wide, so that a bin's index is
  // the bits of w less those of w_0, shifted right (positive doubles order as their bits).
  // envelope_[i] = P_r at bin i's lower edge (lerp of H/sqrt(w)·N there, the expression of at_sq);
  // envelope_[bins] = 0 (beyond the last bin).
  static constexpr int envelope_mantissa_bits = 10;
  static constexpr int envelope_binades = 40;
  std::uint64_t envelope_base_bits_ = 0;  // bits of w_0
  double envelope_cap_w_ = 0.0;           // lower edge of the last bin: larger w are clamped to it
  std::vector<double> envelope_;
};

}  // namespace uav
