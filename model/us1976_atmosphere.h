#pragma once
// U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562, "the report"), complete from
// -5 km to 1000 km geometric altitude Z (paper section 3.4: the atmosphere model).
//
// Below 86 km (report section 1.2.1), with geopotential altitude
//   H = r0 Z / (r0 + Z)
// and seven layers b = 0..6 of constant molecular-scale-temperature gradient
// L_b [K/m'] (report Table 4: H_b = 0, 11, 20, 32, 47, 51, 71 km'; L_b = -6.5,
// 0, 1.0, 2.8, 0, -2.8, -2.0 K/km'):
//   T_M = T_b + L_b (H - H_b)
//   p = p_b [T_b / T_M]^(g0 M0 / (R* L_b))          if L_b != 0  (report eq. 33a)
//   p = p_b exp(-g0 M0 (H - H_b) / (R* T_b))        if L_b == 0  (report eq. 33b)
//   rho = p M0 / (R* T_M)
//   T = T_M (M / M0)   (M/M0 = 1 below 80 km; report Table 8 from 80 to 86 km)
//   a = sqrt(gamma R* T_M / M0)                                  (report eq. 50)
//   mu = beta T^(3/2) / (T + S)                                  (report eq. 51)
// T_b and p_b are computed in the constructor by chaining T_M and eq. 33 from
// T0 = 288.15 K, p0 = 101325 Pa, as the report does; they reproduce Table 4
// (22632.06, 5474.889, 868.0187, 110.9063, 66.93887, 3.956420, 0.3733836 Pa) to
// its printed 7 digits, and p is exactly continuous at every layer boundary.
// M/M0 between the Table 8 nodes (every 0.5 km) is a monotone cubic (C1) instead
// of the report's unstated interpolation; it only affects T and mu, never p,
// rho or a.
//
// From 86 km to 1000 km (report section 1.2.2, Table 5) the kinetic temperature
// is isothermal 86-91 km (T7 = 186.8673 K); elliptical 91-110 km,
//   T = Tc + A sqrt(1 - ((Z - 91 km) / a)^2),
// with Tc, A, a solved from T(91 km) = T7, T(110 km) = 240 K, T'(110 km) =
// 12 K/km as in the report's appendix B (they round to its printed 263.1905 K,
// -76.3232 K, -19.9429 km, which would leave a 2.7e-4 K step at 110 km); linear
// 110-120 km at 12 K/km; exponential 120-1000 km,
//   T = T_inf - (T_inf - T10) exp(-lambda xi),  xi = (Z - Z10)(r0 + Z10) / (r0 + Z),
// T10 = 360 K, T_inf = 1000 K, lambda = 0.01875 /km. Number densities n_i of
// N2, O, O2, Ar, He follow the report's diffusion equations from their 86 km
// values (Table 9):
//   n_i(Z) = n_i(86 km) (T7 / T) exp(-int_86^Z (f_i + v_i / (D_i + K)) dZ)
//   f_i = (g / (R* T)) D_i / (D_i + K) [M_i + M K / D_i + alpha_i R* T' / g]
//                                                             (report eq. 36)
//   v_i / (D_i + K) = Q_i (Z - U_i)^2 exp(-W_i (Z - U_i)^3)
//                   + q_i (u_i - Z)^2 exp(-w_i (u_i - Z)^3)     (report eq. 37)
// with D_i = a_i (T / 273.15)^b_i / n_background (Table 6; background N2 for O
// and O2, N2 + O + O2 for Ar and He), K = 120 m^2/s below 95 km,
// K = 120 exp(1 - 400 / (400 - (Z - 95 km)^2)) m^2/s to 115 km and 0 above, and
// M = M0 below 100 km, the background's mean weight above; for N2,
// f = M g / (R* T) with M = M0 below 100 km and M_N2 above. Atomic hydrogen
// starts at 150 km: upward flux phi = 7.2e11 m^-2 s^-1 to 500 km, where
// n_H = 8.0e10 m^-3, diffusive equilibrium above (tau integral: report eq. 40).
// Then p = sum(n_i) k T and rho = sum(n_i M_i) / N_A.
// The integration follows S. S. Pietrobon's public-domain ussa1976 program
// (PDAS). The constructor integrates with RK4 on a 50 m step and stores ln p,
// ln rho and their derivatives (from the same equations) every 250 m; at()
// evaluates cubic Hermite polynomials between these nodes. Every switch of the
// equations (100, 115, 149, 150, 500 km) is a node, so p and rho are C1 apart
// from the report's own slope changes there. Interpolation error is below 1e-6.
//
// Deviations from the report, each far below its printed precision:
// - p and rho above 86 km are scaled by constant factors (1 - 1.1e-5 and
//   1 - 8e-6) so they equal the lower atmosphere's values at 86 km exactly; the
//   report's two regions meet only to its printed digits. T jumps by 5e-7 relative at 86 km
//   (T7 = 186.8673 K against T_M (M/M0) = 186.86720 K), as in the report.
// - The report switches hydrogen on abruptly at 150 km (a 7.5e-6 relative jump
//   in p). Here n_H is blended in with a C1 smoothstep over 149-150 km, so p and
//   rho are continuous; from 150 km up n_H is the report's.
// - The transport terms v_i / (D_i + K) are kept above 150 km, where the report
//   drops them; their integral above 150 km changes n_i by less than 1e-8.
//
// Above 86 km US76 defines neither speed of sound nor viscosity. at() returns
//   a = sqrt(gamma R* T / M) = sqrt(gamma p / rho),  M = rho R* T / p
// (the kinetic temperature with the local mean molecular weight) and Sutherland
// mu(T) with the kinetic temperature: finite, positive and continuous, but an
// extrapolation of continuum-gas formulas into a free-molecular regime.
//
// Input: geometric altitude above the reference surface [m]. Output:
// AtmosphereState (kinetic temperature [K], p [Pa], rho [kg/m^3], a [m/s], mu
// [Pa s]). Outside [-5 km, 1000 km] at() clamps to the nearest edge or throws
// std::out_of_range naming the altitude, per US1976AtmosphereConfig; a NaN
// altitude always throws std::invalid_argument. Immutable after construction;
// at() is const, allocation-free and takes about 30 ns (Release build).
//
// Constants (report Table 2 and section 1.2): r0 = 6356766 m, g0 = 9.80665 m/s^2,
// M0 = 28.9644 kg/kmol, R* = 8314.32 J/(kmol K), k = 1.380622e-23 J/K,
// N_A = 6.022169e26 /kmol, gamma = 1.4, beta = 1.458e-6 kg/(m s K^1/2),
// S = 110.4 K. These define the standard and are not configurable.

#include <array>
#include <vector>

#include "model/atmosphere.h"

namespace rlvsim {

/// Options of US1976Atmosphere (config: /atmosphere/us1976/...).
struct US1976AtmosphereConfig {
  /// What at() does outside [-5 km, 1000 km].
  enum class OutOfDomain {
    kClamp,  ///< return the state at the nearest edge of the domain
    kThrow,  ///< throw std::out_of_range naming the altitude
  };
  /// [-] out_of_domain: "clamp" (default) or "throw".
  OutOfDomain out_of_domain = OutOfDomain::kClamp;
};

/// U.S. Standard Atmosphere 1976 from -5 km to 1000 km geometric altitude.
class US1976Atmosphere final : public Atmosphere {
 public:
  static constexpr double kMinAltitude_m = -5000.0;    ///< [m] lower edge of the domain
  static constexpr double kMaxAltitude_m = 1000000.0;  ///< [m] upper edge of the domain
  static constexpr double kEarthRadius_m = 6356766.0;  ///< [m] r0 of H(Z) (report Table 2)

  /// Precomputes the layer base values; the 86-1000 km tables are built once
  /// per process, at the first altitude above 86 km.
  explicit US1976Atmosphere(US1976AtmosphereConfig config = {});

  /// Ambient state at geometric altitude [m]; see the file comment.
  AtmosphereState at(double altitude_m) const override;

  /// [m'] geopotential altitude H = r0 Z / (r0 + Z) of geometric altitude Z [m].
  static double geopotential_from_geometric_m(double geometric_m);
  /// [m] geometric altitude Z = r0 H / (r0 - H) of geopotential altitude H [m'].
  static double geometric_from_geopotential_m(double geopotential_m);

 private:
  static constexpr int kLowerLayers = 7;
  static constexpr int kRatioNodes = 13;  // Table 8: 80 to 86 km every 0.5 km

  AtmosphereState lower_at(double z_m) const;
  AtmosphereState upper_at(double z_m) const;
  struct UpperInterval;
  /// The intervals from 86 km to 1000 km, built on the first call (file .cpp).
  const std::vector<UpperInterval>& upper_tables() const;
  std::vector<UpperInterval> build_upper_tables() const;

  US1976AtmosphereConfig config_;
  std::array<double, kLowerLayers> base_temperature_K_{};  ///< [K] T_M at H_b
  std::array<double, kLowerLayers> base_pressure_Pa_{};    ///< [Pa] p at H_b
  std::array<double, kLowerLayers> pressure_exponent_{};   ///< [-] g0 M0 / (R* L_b), 0 if L_b = 0
  std::array<double, kRatioNodes> ratio_slope_per_m_{};    ///< [1/m] d(M/M0)/dZ at Table 8 nodes

  /// Cubic Hermite data of one 250 m interval above 86 km.
  struct UpperInterval {
    double ln_p0, ln_p1;        ///< [-] ln(p / 1 Pa) at the interval's ends
    double dln_p0, dln_p1;      ///< [1/m] d ln p / dZ at the ends, one-sided into the interval
    double ln_rho0, ln_rho1;    ///< [-] ln(rho / 1 kg m^-3) at the ends
    double dln_rho0, dln_rho1;  ///< [1/m] d ln rho / dZ at the ends, one-sided
  };
};

}  // namespace rlvsim
