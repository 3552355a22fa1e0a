#pragma once
// WindPerturbation: a random horizontal wind perturbation profile, smooth in
// altitude, for Monte Carlo dispersions of the wind model (model/wind.h).
//
// Equations. For each component c (north, east):
//   dv_c(h) = sigma_c(h) f_c(h),   f_c(h) = sum_m a_c,m phi_m(h)
// sigma_c(h) [m/s] is the 1-sigma profile, a monotone cubic through the
// table's knots (model/monotone_cubic.h: C1, never below the knot values'
// range between two knots, so sigma >= 0; the end values are held beyond the
// table). a_c,m are standard-normal amplitudes, drawn by the campaign
// (sim/campaign/dispersion.h), 2K+1 per component. The basis is a truncated Fourier
// series of a stationary squared-exponential correlation
// rho(dh) = exp(-dh^2 / (2 L^2)) on the period P = (h_max - h_min) + 4 L,
// with x = h - h_min and omega_j = 2 pi j / P:
//   phi_0 = sqrt(w_0),  phi_(2j-1) = sqrt(w_j) cos(omega_j x),  phi_(2j) = sqrt(w_j) sin(omega_j x)
//   c_j = (L sqrt(2 pi) / P) exp(-omega_j^2 L^2 / 2),  w_0 ~ c_0,  w_j ~ 2 c_j  (j = 1..K),
// normalised so that sum_j w_j = 1. The c_j are the Fourier coefficients of
// the P-periodic sum of rho, so with independent a ~ N(0, 1):
//   E[f(h)] = 0,  E[f(h)^2] = sum_j w_j (cos^2 + sin^2) = 1 exactly at every h,
//   E[f(h) f(h')] = sum_j w_j cos(omega_j (h - h')) ~ rho(h - h') for |h - h'| < P - 4 L,
// hence Var dv_c(h) = sigma_c(h)^2. The 4 L margin keeps the wrap-around
// correlation of the two ends of the table below exp(-8) = 3.4e-4. The
// retained fraction of the spectrum, sum_(j<=K) (w_j before normalising)
// over sum_(all j), must be at least 0.99 (K large enough for L), else the
// model refuses the amplitudes: too few modes would make the profile
// smoother than rho says. f is C-infinity and sigma C1, so dv is C1 in h.
// All amplitudes zero (the nominal config) give exactly zero.
//
// Inputs: geometric altitude h [m]. Output: [dv_north, dv_east] [m/s].
// Parameters (WindPerturbationParameters; config /wind/perturbation,
// sim/config/wind_config.h): the sigma knots, L [m] > 0, the two amplitude vectors
// (same odd length >= 1).
// Pure: evaluate() is const, allocation-free and depends only on h.

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "model/monotone_cubic.h"

namespace rlvsim {

struct WindPerturbationParameters {
  std::vector<double> altitude_m;       ///< [m] sigma knots, strictly increasing, at least 2
  std::vector<double> sigma_north_m_s;  ///< [m/s] >= 0, 1-sigma of the northward wind
  std::vector<double> sigma_east_m_s;   ///< [m/s] >= 0, 1-sigma of the eastward wind
  double correlation_length_m = 5000.0; ///< [m] L of rho(dh) = exp(-dh^2 / (2 L^2)), > 0
  std::vector<double> north_amplitudes; ///< [-] a_north,m, 2K+1 standard normals
  std::vector<double> east_amplitudes;  ///< [-] a_east,m, same length
  std::string source = "wind perturbation";  ///< for messages
};

class WindPerturbation {
 public:
  /// Minimum retained fraction of the correlation spectrum (file comment).
  static constexpr double kMinRetainedSpectrum = 0.99;

  /// Validates (file comment); throws std::invalid_argument naming source.
  explicit WindPerturbation(WindPerturbationParameters parameters);

  /// [m/s] (dv_north, dv_east) at geometric altitude h [m].
  Eigen::Vector2d evaluate(double altitude_m) const;

  /// [-] basis function phi_m(h), m < modes() (for tests).
  double basis(std::size_t m, double altitude_m) const;
  /// [m/s] the 1-sigma profiles at h.
  double sigma_north_m_s(double altitude_m) const { return sigma_north_(altitude_m); }
  double sigma_east_m_s(double altitude_m) const { return sigma_east_(altitude_m); }
  /// 2K+1, the number of amplitudes per component.
  std::size_t modes() const { return 2 * frequencies_ + 1; }
  double period_m() const { return period_m_; }
  /// [-] retained fraction of the spectrum (>= kMinRetainedSpectrum).
  double retained_spectrum_fraction() const { return retained_; }
  /// The smallest odd amplitude count that retains kMinRetainedSpectrum for
  /// this table span and correlation length (for error messages).
  static std::size_t modes_needed(double span_m, double correlation_length_m);
  /// True when every amplitude is zero (evaluate() is then exactly zero).
  bool is_zero() const { return zero_; }

 private:
  /// sum_m A_m phi_m(h) / sqrt(w) style sums of both components at once.
  Eigen::Vector2d unit_sums(double altitude_m) const;

  WindPerturbationParameters p_;
  MonotoneCubic sigma_north_, sigma_east_;
  std::size_t frequencies_ = 0;  ///< K
  double period_m_ = 0.0;        ///< [m] P
  double omega_1_per_m_ = 0.0;   ///< [rad/m] 2 pi / P
  double retained_ = 1.0;
  std::vector<double> sqrt_w_;   ///< [-] sqrt(w_j), j = 0..K
  std::vector<double> north_coefficient_, east_coefficient_;  ///< [-] a_m sqrt(w_j(m))
  bool zero_ = true;
};

}  // namespace rlvsim
