#pragma once
/// @file radio.h
/// Air-to-ground radio: Al-Hourani path loss, received power, SINR and Shannon rate, the link budget,
/// and the tabulated received power used on the hot path.
///
/// Geometry: a UAV at altitude H [m] and a ground user at horizontal distance d [m] are D = sqrt(H²+d²)
/// apart; the elevation angle is θ = atan(H/d) in degrees (90° straight below the UAV).

#include <algorithm>
#include <bit>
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
/// Why: at a fixed altitude P_r depends on the pair only through s = d² [m²], which the interference sum
/// has without a square root, and it needs one P_r per pair. The table samples P_r at the doubles s_i
/// whose bits are those of s_0 (the power of two at or below H²·2^−48) plus i·2^(52 − b), b =
/// mantissa_bits: 2^b samples per binade of s, each bin 2^−b of its binade wide, over 88 binades (d from
/// 2^−24·H to 2^20·H). A pair's bin is then the bits of s less those of s_0, shifted right, and t ∈ [0, 1),
/// its place in the bin, the low bits: P_r ≈ T[i] + t·(T[i+1] − T[i]), linear in s inside the bin. No
/// square root, division, logarithm or power per pair: three multiplications and additions for s,
/// integer operations, one lookup and a lerp (the sum's loop vectorises all but the lookup). Bins in d²
/// are narrow where P_r bends most, directly below the UAV (as 90° − d/H, the elevation angle). Its
/// relative error against received_power_mw is below 5e-6 at every distance up to 1000·H, in open and
/// dense-urban environments, δ from 2 to 4 (tested); closer than 2^−24·H (6 µm at 100 m) P_r is its value
/// there, beyond 2^20·H its value there.
class ReceivedPowerTable {
 public:
  /// Tabulates P_r for `radio` at `altitude_m` [m], 2^`mantissa_bits` samples per binade of s = d²,
  /// `mantissa_bits` in [4, 16] (the default's error is the one stated above). Throws std::invalid_argument naming radio.interference_tolerance when
  /// that is on (> 0) and the table is not non_increasing_in_distance(): its error bound would not hold.
  ReceivedPowerTable(const RadioParams& radio, double altitude_m, int mantissa_bits = 10);

  /// P_r [mW] at squared horizontal distance `horizontal_sq_m2` [m²] (≥ 0).
  [[nodiscard]] double at_sq(double horizontal_sq_m2) const {
    return lerp(clamp_sq(horizontal_sq_m2, floor_sq_m2_, cap_sq_m2_));
  }

  /// Σ_j P_r [mW] from the `count` transmitters at (`xs[j]`, `ys[j]`) [m] to a receiver at (x, y) [m],
  /// summed in j order: the same terms, and the same bits, as adding at_sq(dx² + dy²) for j = 0, 1, ….
  /// Why: the interference sum is the O(users × UAVs) hot loop. The bins and places of a block of
  /// transmitters are computed first by a branch-free loop over structure-of-arrays data, which the
  /// compiler vectorises (2 lanes with SSE2; 4 with AVX2, which the loop uses when the CPU has it, with the
  /// same bits: uav/src/cpu_dispatch.h); the table lookups and the sum follow. No allocation.
  [[nodiscard]] double sum_at(const double* xs, const double* ys, std::size_t count, double x, double y) const;

  /// sum_at for each of `receivers` receivers at (`rx[r]`, `ry[r]`) [m]: `totals[r]` [mW] gets the same bits
  /// as sum_at(xs, ys, count, rx[r], ry[r]) (each receiver's terms summed in j order). Why: one receiver's
  /// sum is a chain of dependent additions; here the receivers are taken four at a time, four independent
  /// chains over the same transmitters, so that their additions overlap and the transmitters' coordinates
  /// are read once per four receivers: 1.2–1.4× the pairs a second of sum_at (docs/performance.md).
  /// No allocation.
  void sum_at_each(const double* xs, const double* ys, std::size_t count, const double* rx, const double* ry,
                   std::size_t receivers, double* totals) const;

  /// Bounds for the approximate interference sum (approximate_interference.h), available when the table
  /// was built with radio.interference_tolerance > 0 (has_bounds()). For each of the `count`
  /// transmitters at (`xs[j]`, `ys[j]`) [m] and the box [x0, x1] × [y0, y1] [m]: hi[j] ≥ at_sq(ρ²) ≥ lo[j]
  /// [mW] for every receiver in the box at horizontal distance ρ (to a relative 1e-15, the rounding of a
  /// look-up where two samples meet). Why: the bounds come from a monotone envelope of at_sq indexed by the
  /// bits of w = H² + ρ², for the box's least and greatest ρ (the envelope's bin edge, where at_sq is a
  /// sample, so that a bound costs a lookup and no lerp): they are at most 2^−10 in w (≲ 0.4 % in P)
  /// looser than at_sq at those distances. Vectorised as sum_at; no allocation.
  void box_bounds(const double* xs, const double* ys, std::size_t count, double x0, double x1, double y0, double y1,
                  double* hi, double* lo) const;
  [[nodiscard]] bool has_bounds() const { return !envelope_.empty(); }

  [[nodiscard]] double altitude_m() const { return altitude_m_; }

  /// True when the samples never increase with s, so that at_sq never increases with the distance
  /// (beyond a rounding of one ulp where two samples meet). It holds whenever η_NLoS ≥ η_LoS (F(u) is
  /// then a product of non-decreasing factors) and may fail otherwise. Why: the approximate interference
  /// sum bounds a cell's received powers by those at its nearest and farthest points, which needs it.
  [[nodiscard]] bool non_increasing_in_distance() const { return non_increasing_; }

 private:
  friend struct detail::ReceivedPowerKernels;

  // The table at s = d² ∈ [s_0, cap_sq_m2_]: T[i] + t·(T[i+1] − T[i]), i the bin of s and t ∈ [0, 1) its
  // place in the bin, both from the bits of s less those of s_0 (positive doubles order as their bits;
  // s_0 is a power of two, so the difference's low bits are s's own, linear in s within a binade).
  // t = (those low `shift_` bits)·2^−shift_, exactly: the bits under 1.0's exponent, less 1, times 2^b.
  // s clamped into [floor, cap] = [s_0, cap_sq_m2_] (at_sq's and sum_at's, which passes them as locals its
  // loop keeps in registers). In this order a NaN becomes s_0 (a NaN argument is never returned), so no
  // input reads outside the table.
  [[nodiscard]] static double clamp_sq(double s, double floor, double cap) {
    return std::min(cap, std::max(floor, s));
  }
  [[nodiscard]] double lerp(double s) const {
    const std::uint64_t offset = std::bit_cast<std::uint64_t>(s) - base_bits_;
    const std::uint64_t i = offset >> shift_;
    const double t = (std::bit_cast<double>((offset & place_mask_) | kOneBits) - 1.0) * place_scale_;
    const Sample& sample = samples_[static_cast<std::size_t>(i)];
    return sample.value + t * sample.step;
  }
  static constexpr std::uint64_t kOneBits = 0x3ff0000000000000ULL;  // the bits of 1.0

  struct Sample {
    double value;  // P_r [mW] at s_i
    double step;   // value at i + 1 minus value at i [mW] (one cache line holds both)
  };
  double altitude_m_;
  double altitude_sq_m2_;
  int shift_;                     // 52 − mantissa bits
  std::uint64_t base_bits_ = 0;   // bits of s_0
  std::uint64_t place_mask_ = 0;  // the low `shift_` bits
  double place_scale_ = 1.0;      // 2^(mantissa bits)
  double floor_sq_m2_ = 0.0;      // s_0 [m²]: smaller s are raised to it
  double cap_sq_m2_ = 0.0;        // lower edge of the last bin [m²]: larger s are clamped to it
  bool non_increasing_ = true;
  std::vector<Sample> samples_;   // one per bin; the last bin's step is 0
  static constexpr int kBinades = 88;

  // The envelope of box_bounds: bins of w = H² + ρ² [m²] from w_0, the power of two at or below H², to
  // w_0·2^envelope_binades, each 2^−envelope_mantissa_bits of its binade wide, so that a bin's index is
  // the bits of w less those of w_0, shifted right (positive doubles order as their bits).
  // envelope_[i] = P_r at bin i's lower edge (at_sq's lerp there);
  // envelope_[bins] = 0 (beyond the last bin).
  static constexpr int envelope_mantissa_bits = 10;
  static constexpr int envelope_binades = 40;
  std::uint64_t envelope_base_bits_ = 0;  // bits of w_0
  double envelope_cap_w_ = 0.0;           // lower edge of the last bin: larger w are clamped to it
  std::vector<double> envelope_;
};

}  // namespace uav
