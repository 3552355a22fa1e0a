#include "model/us1976_atmosphere.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace rlvsim {
namespace {

// ---- Constants of the standard (NOAA-S/T 76-1562, Table 2 and section 1.2) ----
constexpr double kR0 = US1976Atmosphere::kEarthRadius_m;  // [m] r0
constexpr double kG0 = 9.80665;                           // [m/s^2] g0
constexpr double kM0 = 28.9644;                           // [kg/kmol] sea-level mean molecular weight
constexpr double kRStar = 8314.32;                        // [J/(kmol K)] R*
constexpr double kBoltzmann = 1.380622e-23;               // [J/K] k
constexpr double kAvogadro = 6.022169e26;                 // [1/kmol] N_A
constexpr double kGamma = 1.4;                            // [-] ratio of specific heats
constexpr double kSutherlandBeta = 1.458e-6;              // [kg/(m s K^1/2)] beta
constexpr double kSutherlandS = 110.4;                    // [K] S
constexpr double kT0 = 288.15;                            // [K] sea-level temperature
constexpr double kP0 = 101325.0;                          // [Pa] sea-level pressure

// ---- Below 86 km: report Table 4 --------------------------------------------------
constexpr std::array<double, 7> kBaseGeopotential_m = {0.0,     11000.0, 20000.0, 32000.0,
                                                       47000.0, 51000.0, 71000.0};
constexpr std::array<double, 7> kLapseRate_K_m = {-0.0065, 0.0, 0.0010, 0.0028, 0.0, -0.0028, -0.0020};

// Report Table 8: M/M0 from 80 km to 86 km geometric, every 0.5 km.
constexpr double kRatioStart_m = 80000.0;
constexpr double kRatioStep_m = 500.0;
constexpr std::array<double, 13> kMolecularWeightRatio = {
    1.000000, 0.999996, 0.999989, 0.999971, 0.999941, 0.999909, 0.999870,
    0.999829, 0.999786, 0.999741, 0.999694, 0.999641, 0.999579};

// ---- 86 km to 1000 km: report section 1.2.2, Tables 5 to 9 ----------------------
constexpr double kZ7 = 86000.0;       // [m]
constexpr double kZ8 = 91000.0;       // [m] end of the isothermal segment
constexpr double kZ9 = 110000.0;      // [m] end of the elliptical segment
constexpr double kZ10 = 120000.0;     // [m] end of the linear segment
constexpr double kZ12 = 1000000.0;    // [m] top of the model
constexpr double kT7 = 186.8673;      // [K]
constexpr double kT9 = 240.0;         // [K]
constexpr double kT10 = 360.0;        // [K]
constexpr double kTinf = 1000.0;      // [K]
constexpr double kLapse9 = 0.012;     // [K/m] 110-120 km
constexpr double kLambda = 1.875e-5;  // [1/m]

constexpr double kZMixed = 100000.0;     // [m] N2 (and eq. 36's M) switch from M0 to diffusive weights
constexpr double kZEddyPeak = 95000.0;   // [m] eddy diffusion constant below
constexpr double kZEddyEnd = 115000.0;   // [m] eddy diffusion zero above
constexpr double kEddyK7 = 120.0;        // [m^2/s]
constexpr double kEddyWidth2 = 4.0e8;    // [m^2] (20 km)^2
constexpr double kZHydrogen = 150000.0;  // [m] start of hydrogen
constexpr double kZHydrogenTop = 500000.0;  // [m] n_H fixed here, flux ends
constexpr double kHydrogenRamp_m = 1000.0;  // [m] width of the C1 blend below 150 km (not US76)
constexpr double kHydrogen500 = 8.0e10;     // [1/m^3]
constexpr double kHydrogenFlux = 7.2e11;    // [1/(m^2 s)] phi
constexpr double kTd = 273.15;              // [K] reference temperature of D_i

enum Species { kN2 = 0, kO, kO2, kAr, kHe, kH, kSpecies };
// Report Table 3 (O, H: half of O2, H2).
constexpr std::array<double, kSpecies> kSpeciesM = {28.0134, 15.9994, 31.9988, 39.948, 4.0026, 1.00797};
// Report Table 9: number densities at 86 km [1/m^3].
constexpr std::array<double, 5> kN7 = {1.129794e20, 8.6e16, 3.030898e19, 1.351400e18, 7.5817e14};
// Report Table 6: thermal diffusion alpha_i, a_i [1/(m s)], b_i.
constexpr std::array<double, kSpecies> kAlpha = {0.0, 0.0, 0.0, 0.0, -0.40, -0.25};
constexpr std::array<double, kSpecies> kDiffA = {0.0, 6.986e20, 4.863e20, 4.487e20, 1.700e21, 3.305e21};
constexpr std::array<double, kSpecies> kDiffB = {0.0, 0.750, 0.750, 0.870, 0.691, 0.500};
// Report Table 7, converted from km to m: Q_i [1/m^3], U_i [m], W_i [1/m^3].
constexpr std::array<double, kSpecies> kFluxQ = {0.0,          -5.809644e-13, 1.366212e-13,
                                                 9.434079e-14, -2.457369e-13, 0.0};
constexpr std::array<double, kSpecies> kFluxU = {0.0, 56903.11, 86000.0, 86000.0, 86000.0, 0.0};
constexpr std::array<double, kSpecies> kFluxW = {0.0,          2.706240e-14, 8.333333e-14,
                                                 8.333333e-14, 6.666667e-13, 0.0};
constexpr double kFluxQO = -3.416248e-12;  // [1/m^3] q for O, below u = 97 km only
constexpr double kFluxUO = 97000.0;        // [m]
constexpr double kFluxWO = 5.008765e-13;   // [1/m^3]

// Numerical grid (not part of the standard): Hermite nodes every kNodeStep_m, RK4
// substeps of kNodeStep_m / kSubsteps. Every kink of the equations (100, 115, 149,
// 150, 500 km) is a node, so no RK4 step straddles one.
constexpr double kNodeStep_m = 250.0;
constexpr int kSubsteps = 5;
constexpr int kUpperIntervals = static_cast<int>((kZ12 - kZ7) / kNodeStep_m);

double gravity_m_s2(double z_m) {
  const double r = kR0 / (kR0 + z_m);
  return kG0 * r * r;
}

/// Elliptical segment T = Tc + A sqrt(1 - ((Z - Z8) / a)^2), 91-110 km. Tc, A and
/// a follow from T(Z8) = T7, T(Z9) = T9 and dT/dZ(Z9) = 12 K/km (report appendix
/// B, eq. B-5, B-8, B-9): 263.19048 K, -76.32318 K, -19942.875 m, which round to
/// the report's printed 263.1905 K, -76.3232 K, -19.9429 km. The printed values
/// would leave a 2.7e-4 K step at 110 km.
struct Ellipse {
  double tc_K, a_K, a_m;
};

const Ellipse& ellipse() {
  static const Ellipse e = [] {
    const double dz = kZ9 - kZ8;
    const double tc =
        (kLapse9 * dz * kT9 + kT7 * kT7 - kT9 * kT9) / (kLapse9 * dz + 2.0 * kT7 - 2.0 * kT9);
    const double a_K = kT7 - tc;
    const double a_m = -dz * a_K / std::sqrt(a_K * a_K - (kT9 - tc) * (kT9 - tc));
    return Ellipse{tc, a_K, a_m};
  }();
  return e;
}

/// Kinetic temperature [K] and dT/dZ [K/m] above 86 km (report Table 5 segments).
void upper_temperature(double z_m, double& t_K, double& dt_K_m) {
  if (z_m <= kZ8) {
    t_K = kT7;
    dt_K_m = 0.0;
  } else if (z_m <= kZ9) {
    const Ellipse& e = ellipse();
    const double x = (z_m - kZ8) / e.a_m;
    const double root = std::sqrt(std::max(0.0, 1.0 - x * x));
    t_K = e.tc_K + e.a_K * root;
    dt_K_m = -e.a_K * x / (e.a_m * root);
  } else if (z_m <= kZ10) {
    t_K = kT9 + kLapse9 * (z_m - kZ9);
    dt_K_m = kLapse9;
  } else {
    const double ratio = (kR0 + kZ10) / (kR0 + z_m);
    const double decay = (kTinf - kT10) * std::exp(-kLambda * (z_m - kZ10) * ratio);
    t_K = kTinf - decay;
    dt_K_m = kLambda * ratio * ratio * decay;
  }
}

/// [m^2/s] eddy diffusion coefficient K(Z).
double eddy_diffusion(double z_m) {
  if (z_m < kZEddyPeak) return kEddyK7;
  const double x2 = (z_m - kZEddyPeak) * (z_m - kZEddyPeak);
  if (x2 >= kEddyWidth2) return 0.0;
  return kEddyK7 * std::exp(1.0 - kEddyWidth2 / (kEddyWidth2 - x2));
}

/// [1/m] transport term v_i / (D_i + K) of eq. 37.
double transport_term(int i, double z_m) {
  const double x = z_m - kFluxU[i];
  double v = kFluxQ[i] * x * x * std::exp(-kFluxW[i] * x * x * x);
  if (i == kO && z_m < kFluxUO) {
    const double y = kFluxUO - z_m;
    v += kFluxQO * y * y * std::exp(-kFluxWO * y * y * y);
  }
  return v;
}

/// State of the upward integration: I_i = int_86^Z f_i dZ for N2..He, the tau
/// integral J = int_150^Z g M_H / (R* T) dZ and the hydrogen flux integral
/// G = int_150^Z phi / D_H (T / T11)^(1 + alpha_H) exp(J) dZ.
constexpr int kIntegrals = 7;
constexpr int kJ = 5;
constexpr int kG = 6;
using IntegralState = std::array<double, kIntegrals>;

/// Number densities of N2..He [1/m^3] from the integrals.
std::array<double, 5> heavy_densities(const IntegralState& s, double t_K) {
  std::array<double, 5> n{};
  for (int i = 0; i < 5; ++i) n[i] = kN7[i] * (kT7 / t_K) * std::exp(-s[i]);
  return n;
}

/// f_i + v_i / (D_i + K) [1/m] for N2..He and D_H [m^2/s] at Z. branch_m selects the
/// side of the report's switches (100 km, 115 km) so that a kink lies on a node.
struct HeavyRates {
  std::array<double, 5> f{};
  double hydrogen_diffusion_m2_s = 0.0;
};

HeavyRates heavy_rates(double z_m, double branch_m, double t_K, double dt_K_m,
                       const std::array<double, 5>& n) {
  HeavyRates r;
  const double g = gravity_m_s2(z_m);
  const double g_over_rt = g / (kRStar * t_K);
  const bool mixed = branch_m < kZMixed;
  const bool eddy = branch_m < kZEddyEnd;
  const double k_eddy = eddy ? eddy_diffusion(z_m) : 0.0;

  // N2: f = M g / (R* T), M = M0 while mixed.
  r.f[kN2] = (mixed ? kM0 : kSpeciesM[kN2]) * g_over_rt;

  for (int i = kO; i <= kHe; ++i) {
    // Background gas of D_i and of M (report text to eq. 36): N2 for O and O2,
    // N2 + O + O2 for Ar and He.
    const int last_background = (i == kO || i == kO2) ? kN2 : kO2;
    double n_background = 0.0;
    double nm_background = 0.0;
    for (int j = kN2; j <= last_background; ++j) {
      n_background += n[j];
      nm_background += n[j] * kSpeciesM[j];
    }
    const double thermal = kAlpha[i] * dt_K_m / t_K;
    double f;
    if (eddy) {
      const double d = kDiffA[i] * std::pow(t_K / kTd, kDiffB[i]) / n_background;
      const double m_mean = mixed ? kM0 : nm_background / n_background;
      f = (g_over_rt * (d * kSpeciesM[i] + k_eddy * m_mean) + d * thermal) / (d + k_eddy);
    } else {
      f = g_over_rt * kSpeciesM[i] + thermal;
    }
    r.f[i] = f + transport_term(i, z_m);
  }
  double n_heavy = 0.0;
  for (double ni : n) n_heavy += ni;
  r.hydrogen_diffusion_m2_s = kDiffA[kH] * std::pow(t_K / kTd, kDiffB[kH]) / n_heavy;
  return r;
}

/// dI/dZ of the integration state.
IntegralState integral_rates(double z_m, double branch_m, const IntegralState& s, double t11_K) {
  double t_K, dt_K_m;
  upper_temperature(z_m, t_K, dt_K_m);
  const auto n = heavy_densities(s, t_K);
  const HeavyRates r = heavy_rates(z_m, branch_m, t_K, dt_K_m, n);
  IntegralState rate{};
  for (int i = 0; i < 5; ++i) rate[i] = r.f[i];
  if (branch_m >= kZHydrogen) {
    rate[kJ] = gravity_m_s2(z_m) * kSpeciesM[kH] / (kRStar * t_K);
    if (branch_m < kZHydrogenTop) {
      rate[kG] = kHydrogenFlux / r.hydrogen_diffusion_m2_s * std::pow(t_K / t11_K, 1.0 + kAlpha[kH]) *
                 std::exp(s[kJ]);
    }
  }
  return rate;
}

double smoothstep(double s) { return s * s * (3.0 - 2.0 * s); }
double smoothstep_slope(double s) { return 6.0 * s * (1.0 - s); }

std::string altitude_text(double altitude_m) {
  std::ostringstream os;
  os.precision(17);
  os << altitude_m;
  return os.str();
}

double sutherland_viscosity(double t_K) {
  return kSutherlandBeta * t_K * std::sqrt(t_K) / (t_K + kSutherlandS);
}

}  // namespace

double US1976Atmosphere::geopotential_from_geometric_m(double geometric_m) {
  return kR0 * geometric_m / (kR0 + geometric_m);
}

double US1976Atmosphere::geometric_from_geopotential_m(double geopotential_m) {
  return kR0 * geopotential_m / (kR0 - geopotential_m);
}

US1976Atmosphere::US1976Atmosphere(US1976AtmosphereConfig config) : config_(config) {
  // Layer base values by chaining eq. 33a/b from sea level (reproduces Table 4).
  const double g0m0_over_r = kG0 * kM0 / kRStar;
  base_temperature_K_[0] = kT0;
  base_pressure_Pa_[0] = kP0;
  for (int b = 0; b < kLowerLayers; ++b) {
    const double lapse = kLapseRate_K_m[b];
    pressure_exponent_[b] = lapse != 0.0 ? g0m0_over_r / lapse : 0.0;
    if (b + 1 == kLowerLayers) break;
    const double dh = kBaseGeopotential_m[b + 1] - kBaseGeopotential_m[b];
    const double t_top = base_temperature_K_[b] + lapse * dh;
    base_temperature_K_[b + 1] = t_top;
    base_pressure_Pa_[b + 1] =
        lapse != 0.0
            ? base_pressure_Pa_[b] * std::pow(base_temperature_K_[b] / t_top, pressure_exponent_[b])
            : base_pressure_Pa_[b] * std::exp(-g0m0_over_r * dh / base_temperature_K_[b]);
  }

  // Monotone (Fritsch-Carlson) slopes of M/M0 at the Table 8 nodes; zero at 80 km
  // so that T is C1 where M/M0 leaves 1.
  std::array<double, kRatioNodes - 1> secant{};
  for (int k = 0; k + 1 < kRatioNodes; ++k) {
    secant[k] = (kMolecularWeightRatio[k + 1] - kMolecularWeightRatio[k]) / kRatioStep_m;
  }
  ratio_slope_per_m_[0] = 0.0;
  for (int k = 1; k + 1 < kRatioNodes; ++k) {
    const double a = secant[k - 1];
    const double b = secant[k];
    ratio_slope_per_m_[k] = (a * b > 0.0) ? 2.0 * a * b / (a + b) : 0.0;
  }
  // 86 km end: three-point one-sided slope, limited to keep the last piece monotone.
  const double last = secant[kRatioNodes - 2];
  double end = 1.5 * last - 0.5 * secant[kRatioNodes - 3];
  if (end * last <= 0.0) end = 0.0;
  if (std::abs(end) > 3.0 * std::abs(last)) end = 3.0 * last;
  ratio_slope_per_m_[kRatioNodes - 1] = end;

}

const std::vector<US1976Atmosphere::UpperInterval>& US1976Atmosphere::upper_tables() const {
  // The tables above 86 km depend on the standard's constants alone (not on
  // the config), so they are built once per process, and only when an
  // altitude above 86 km is first asked for: building them is a noticeable
  // part of a start-up (docs/performance.md, Start-up), and the WBRV mission
  // never climbs above 70 km. Thread-safe static initialisation; from then on
  // the tables never change, so every evaluation is a function of its
  // arguments.
  static const std::vector<UpperInterval> tables = build_upper_tables();
  return tables;
}

// Long because its four stages (the upward integration, the hydrogen column,
// the node values, the match at 86 km) share the integrals of one pass and
// the 150 km blend constants; split, the same arrays would travel through
// every signature. Each stage is marked by its comment.
std::vector<US1976Atmosphere::UpperInterval> US1976Atmosphere::build_upper_tables() const {
  std::vector<UpperInterval> upper;
  double t11_K, unused;
  upper_temperature(kZHydrogenTop, t11_K, unused);

  // Upward RK4 through all nodes, storing the integrals at each node.
  const int nodes = kUpperIntervals + 1;
  std::vector<IntegralState> state(nodes);
  IntegralState s{};
  state[0] = s;
  const double h = kNodeStep_m / kSubsteps;
  for (int k = 0; k < kUpperIntervals; ++k) {
    const double z_start = kZ7 + k * kNodeStep_m;
    const double branch = z_start + 0.5 * kNodeStep_m;
    for (int m = 0; m < kSubsteps; ++m) {
      const double z = z_start + m * h;
      const IntegralState k1 = integral_rates(z, branch, s, t11_K);
      IntegralState tmp;
      for (int c = 0; c < kIntegrals; ++c) tmp[c] = s[c] + 0.5 * h * k1[c];
      const IntegralState k2 = integral_rates(z + 0.5 * h, branch, tmp, t11_K);
      for (int c = 0; c < kIntegrals; ++c) tmp[c] = s[c] + 0.5 * h * k2[c];
      const IntegralState k3 = integral_rates(z + 0.5 * h, branch, tmp, t11_K);
      for (int c = 0; c < kIntegrals; ++c) tmp[c] = s[c] + h * k3[c];
      const IntegralState k4 = integral_rates(z + h, branch, tmp, t11_K);
      for (int c = 0; c < kIntegrals; ++c)
        s[c] += h / 6.0 * (k1[c] + 2.0 * k2[c] + 2.0 * k3[c] + k4[c]);
    }
    state[k + 1] = s;
  }

  const int node_500 = static_cast<int>(std::lround((kZHydrogenTop - kZ7) / kNodeStep_m));
  const int node_150 = static_cast<int>(std::lround((kZHydrogen - kZ7) / kNodeStep_m));
  const double tau_500 = state[node_500][kJ];
  const double g_500 = state[node_500][kG];

  // Hydrogen number density and its derivative at node Z; branch_m selects the
  // side of 500 km (flux or no flux).
  auto hydrogen = [&](int node, double branch_m, double t_K, double dt_K_m, double d_h, double& n_h,
                      double& dn_h) {
    const double z = kZ7 + node * kNodeStep_m;
    const IntegralState& st = state[node];
    const double column =
        z <= kZHydrogenTop ? kHydrogen500 + std::exp(-tau_500) * (g_500 - st[kG]) : kHydrogen500;
    n_h = column * std::pow(t11_K / t_K, 1.0 + kAlpha[kH]) * std::exp(tau_500 - st[kJ]);
    dn_h =
        -n_h * ((1.0 + kAlpha[kH]) * dt_K_m / t_K + gravity_m_s2(z) * kSpeciesM[kH] / (kRStar * t_K));
    if (branch_m < kZHydrogenTop) dn_h -= kHydrogenFlux / d_h;
  };

  // n_H(150 km) and its slope just above, for the C1 blend below 150 km.
  double n_h150, dn_h150;
  {
    double t, dt;
    upper_temperature(kZHydrogen, t, dt);
    const auto n = heavy_densities(state[node_150], t);
    const HeavyRates r = heavy_rates(kZHydrogen, kZHydrogen + 1.0, t, dt, n);
    hydrogen(node_150, kZHydrogen + 1.0, t, dt, r.hydrogen_diffusion_m2_s, n_h150, dn_h150);
  }
  const double k_h150 = dn_h150 / n_h150;

  // ln p, ln rho and their one-sided derivatives at a node, for an interval whose
  // midpoint is branch_m.
  struct NodeValues {
    double ln_p, dln_p, ln_rho, dln_rho;
  };
  auto node_values = [&](int node, double branch_m) {
    const double z = kZ7 + node * kNodeStep_m;
    double t, dt;
    upper_temperature(z, t, dt);
    const auto n_heavy = heavy_densities(state[node], t);
    const HeavyRates r = heavy_rates(z, branch_m, t, dt, n_heavy);
    std::array<double, kSpecies> n{}, dn{};
    for (int i = 0; i < 5; ++i) {
      n[i] = n_heavy[i];
      dn[i] = -n[i] * (dt / t + r.f[i]);
    }
    if (branch_m >= kZHydrogen) {
      hydrogen(node, branch_m, t, dt, r.hydrogen_diffusion_m2_s, n[kH], dn[kH]);
    } else if (branch_m >= kZHydrogen - kHydrogenRamp_m) {
      const double sramp = (z - (kZHydrogen - kHydrogenRamp_m)) / kHydrogenRamp_m;
      const double e = n_h150 * std::exp(k_h150 * (z - kZHydrogen));
      n[kH] = smoothstep(sramp) * e;
      dn[kH] = e * (smoothstep_slope(sramp) / kHydrogenRamp_m + smoothstep(sramp) * k_h150);
    }
    double sum_n = 0.0, sum_dn = 0.0, sum_nm = 0.0, sum_dnm = 0.0;
    for (int i = 0; i < kSpecies; ++i) {
      sum_n += n[i];
      sum_dn += dn[i];
      sum_nm += n[i] * kSpeciesM[i];
      sum_dnm += dn[i] * kSpeciesM[i];
    }
    return NodeValues{std::log(sum_n * kBoltzmann * t), dt / t + sum_dn / sum_n,
                      std::log(sum_nm / kAvogadro), sum_dnm / sum_nm};
  };

  upper.resize(kUpperIntervals);
  for (int k = 0; k < kUpperIntervals; ++k) {
    const double branch = kZ7 + (k + 0.5) * kNodeStep_m;
    const NodeValues lo = node_values(k, branch);
    const NodeValues hi = node_values(k + 1, branch);
    upper[k] = UpperInterval{lo.ln_p,   hi.ln_p,   lo.dln_p,   hi.dln_p,
                              lo.ln_rho, hi.ln_rho, lo.dln_rho, hi.dln_rho};
  }

  // Scale p and rho above 86 km so the two regions meet exactly at 86 km.
  const AtmosphereState at86 = lower_at(kZ7);
  const double dln_p = std::log(at86.pressure_Pa) - upper[0].ln_p0;
  const double dln_rho = std::log(at86.density_kg_m3) - upper[0].ln_rho0;
  for (UpperInterval& u : upper) {
    u.ln_p0 += dln_p;
    u.ln_p1 += dln_p;
    u.ln_rho0 += dln_rho;
    u.ln_rho1 += dln_rho;
  }
  return upper;
}

AtmosphereState US1976Atmosphere::lower_at(double z_m) const {
  const double h = geopotential_from_geometric_m(z_m);
  int b = kLowerLayers - 1;
  while (b > 0 && h < kBaseGeopotential_m[b]) --b;
  const double dh = h - kBaseGeopotential_m[b];
  const double t_m = base_temperature_K_[b] + kLapseRate_K_m[b] * dh;
  AtmosphereState s;
  s.pressure_Pa =
      kLapseRate_K_m[b] != 0.0
          ? base_pressure_Pa_[b] * std::pow(base_temperature_K_[b] / t_m, pressure_exponent_[b])
          : base_pressure_Pa_[b] * std::exp(-kG0 * kM0 * dh / (kRStar * base_temperature_K_[b]));
  double ratio = 1.0;
  if (z_m > kRatioStart_m) {
    const double x = (z_m - kRatioStart_m) / kRatioStep_m;
    const int k = std::min(static_cast<int>(x), kRatioNodes - 2);
    const double t = x - k;
    const double t2 = t * t;
    const double t3 = t2 * t;
    ratio = (2.0 * t3 - 3.0 * t2 + 1.0) * kMolecularWeightRatio[k] +
            (t3 - 2.0 * t2 + t) * kRatioStep_m * ratio_slope_per_m_[k] +
            (-2.0 * t3 + 3.0 * t2) * kMolecularWeightRatio[k + 1] +
            (t3 - t2) * kRatioStep_m * ratio_slope_per_m_[k + 1];
  }
  s.temperature_K = t_m * ratio;
  s.density_kg_m3 = s.pressure_Pa * kM0 / (kRStar * t_m);
  s.speed_of_sound_m_s = std::sqrt(kGamma * kRStar * t_m / kM0);
  s.viscosity_Pa_s = sutherland_viscosity(s.temperature_K);
  return s;
}

AtmosphereState US1976Atmosphere::upper_at(double z_m) const {
  const double x = (z_m - kZ7) / kNodeStep_m;
  const int k = std::clamp(static_cast<int>(x), 0, kUpperIntervals - 1);
  const double t = x - k;
  const double t2 = t * t;
  const double t3 = t2 * t;
  const double h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
  const double h10 = (t3 - 2.0 * t2 + t) * kNodeStep_m;
  const double h01 = -2.0 * t3 + 3.0 * t2;
  const double h11 = (t3 - t2) * kNodeStep_m;
  const UpperInterval& u = upper_tables()[static_cast<std::size_t>(k)];
  AtmosphereState s;
  s.pressure_Pa = std::exp(h00 * u.ln_p0 + h10 * u.dln_p0 + h01 * u.ln_p1 + h11 * u.dln_p1);
  s.density_kg_m3 = std::exp(h00 * u.ln_rho0 + h10 * u.dln_rho0 + h01 * u.ln_rho1 + h11 * u.dln_rho1);
  double dt_unused;
  upper_temperature(z_m, s.temperature_K, dt_unused);
  // Not defined by US76 above 86 km: gamma R* T / M with the local M = rho R* T / p.
  s.speed_of_sound_m_s = std::sqrt(kGamma * s.pressure_Pa / s.density_kg_m3);
  s.viscosity_Pa_s = sutherland_viscosity(s.temperature_K);
  return s;
}

AtmosphereState US1976Atmosphere::at(double altitude_m) const {
  if (std::isnan(altitude_m)) {
    throw std::invalid_argument("US1976Atmosphere::at: altitude is NaN");
  }
  double z = altitude_m;
  if (z < kMinAltitude_m || z > kMaxAltitude_m) {
    if (config_.out_of_domain == US1976AtmosphereConfig::OutOfDomain::kThrow) {
      throw std::out_of_range("US1976Atmosphere::at: geometric altitude " + altitude_text(altitude_m) +
                              " m is outside the US 1976 domain [-5000 m, 1000000 m]");
    }
    z = std::clamp(z, kMinAltitude_m, kMaxAltitude_m);
  }
  return z <= kZ7 ? lower_at(z) : upper_at(z);
}

}  // namespace rlvsim
