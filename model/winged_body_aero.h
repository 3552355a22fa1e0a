#pragma once
// WingedBodyAero: aerodynamic coefficients and loads of the winged body in
// descent, a table build-up of basic data, control-surface increments and
// rate damping (paper section 3.7, eq. 23-30).
//
// Coefficients (every table lookup clamps at its grid edges; Mach, alpha,
// beta, deflections in the tables' own axes, see "Tables" below):
//   CL = CL_basic(M, a) + k_e sum_i dCL_e(M, a, de_i) + dCL_bf(M, a, dbf) + dCL_sb(M, a, dsb)   (eq. 24)
//   CD, Cm the same way (eq. 25, 28); four elevons i = inner/outer left/right
//   CS = sgn(b) CY_basic(M, a, |b|) + [dCY_b,e(M, a, de_mean) + dCY_b,sb(M, a, dsb)] b
//        + CY_da(M, a, de_mean) da + CY_dr(M, a, dsb) dr                                     (eq. 26)
//   Cn, Cl the same way (eq. 29, 30), plus the damping terms
//   Cl += Clp(M) p b/2V + Clr(M) r b/2V,  Cn += Cnp(M) p b/2V + Cnr(M) r b/2V,
//   Cm += Cmq(M, a) q c/2V
// with de_mean the mean of the four elevons, the aileron
//   da = w_outer (de_outer_left - de_outer_right)/2 + w_inner (de_inner_left - de_inner_right)/2
// and the rudder dr = k_r (dr_left + dr_right).
// Loads (eq. 23, 28-30):
//   F_body = q S C_stability_to_body [-CD, CS, -CL],  C_stability_to_body = R2(-alpha)^T
//   M_mrc  = q S [b Cl, c Cm, b Cn]  (body axes, about the moment reference centre)
//   M_cm   = M_mrc + (r_mrc - r_cm) x F_body
// CL, CD are stability-axis coefficients; the stability and body y axes
// coincide, so CS is also the body side-force coefficient; Cl, Cm, Cn are
// body-axis coefficients (the Shuttle data-book convention of the source).
//
// Inputs: AirData (Mach, alpha, beta [rad], airspeed [m/s], dynamic pressure
// [Pa]); omega_air_body [rad/s], the body rates p, q, r w.r.t. the air mass,
// body axes; SurfaceDeflections [rad]; the centre of mass r_cm [m].
// Positions are in body axes from the body reference point at the nose tip:
// x forward (stations behind the nose are negative), y starboard, z down.
// Outputs: coefficients [-] and AeroLoads (F_body [N], M about the CM [N m]).
//
// Sign conventions (those of the source tables): elevons and body flap
// positive trailing edge down (nose-down dCm); aileron positive = left
// trailing edge down (roll right, Cl > 0); rudder positive trailing edge left
// (CY > 0, Cn < 0); speed brake = total flare angle of the split rudders, 0 =
// closed; beta positive with the air coming from the right (v > 0).
//
// Tables (Table members; the model checks their axis names at construction,
// so a table in degrees cannot slip in; each may instead be a 0-D constant,
// e.g. Table::constant(0) to switch a term off):
//   basic                          (mach, alpha_rad)                    CL, CD, Cm
//   elevon, body_flap, speed_brake (mach, alpha_rad, elevon_rad | bodyflap_rad | speedbrake_rad)  dCL, dCD, dCm
//   lateral_basic                  (mach, alpha_rad, beta_rad), beta >= 0, zero at beta = 0   CY, Cn, Cl
//   lateral_elevon_per_rad_beta    (mach, alpha_rad, elevon_rad)        dCY_b, dCn_b, dCl_b [1/rad of beta]
//   lateral_speed_brake_per_rad_beta (mach, alpha_rad, speedbrake_rad)  [1/rad of beta]
//   aileron_per_rad                (mach, alpha_rad, elevon_rad)        CY_da, Cn_da, Cl_da [1/rad]
//   rudder_per_rad                 (mach, alpha_rad, speedbrake_rad)    CY_dr, Cn_dr, Cl_dr [1/rad]
//   Clp, Clr, Cnp, Cnr             (mach)
//   Cmq                            (mach, alpha_rad)
// Unit conversion from the data files (degrees) is done by the config parser
// (sim/config/aero_config.h), so everything inside the model is SI and radians.
//
// Uncertainty (dispersions; WingedBodyAeroUncertainty, config key
// "uncertainty", sim/config/aero_config.h): each total coefficient C of CL, CD, CS,
// Cl, Cm, Cn becomes scale_C C + offset_C (model/aero_uncertainty.h), C being
// the whole build-up above including its rate terms. The derivatives the
// model reports (pitch_control_slopes, surface_effectiveness) are those of the
// dispersed coefficients: the nominal slopes times scale_C (offsets have no
// slope), so the control effectiveness, the trim feedforward and the
// point-mass trim stay consistent with the loads. The moment coefficients are
// dispersed about the MRC; the transfer to the CM uses the dispersed CL, CD.
// Defaults scale 1, offset 0 give the nominal coefficients bit for bit.
//
// Assumptions and limits: the WBRV's four elevons each carry the share k_e
// (default 1/4) of the Shuttle elevon increment at their own deflection, so
// equal deflections reproduce the Shuttle's elevator; the left and right
// rudders each carry half of the Shuttle rudder. Terms of eq. 24-30 without
// data (flexibility, landing gear, ground effect, jets, force rate terms,
// rudder effect on CL/CD/Cm) are absent. Outside the tables' range the values
// are held (Mach below 0.25 takes the Mach 0.25 data). V in the rate terms is
// floored at min_airspeed_m_s.
//
// Pure: every method is const, allocation-free and depends only on its
// arguments; the piecewise-linear tables are continuous, so there is no
// discrete mode and no event function. The methods taking a Condition write
// into it (its located Mach and alpha and its last look-ups) and nothing
// else.
//
// Cost (docs/performance.md, Shared table searches): the build-up is about
// 120 3-D table look-ups per model evaluation of the mission (the loads, the
// trim moment at zero deflections, L/D at the scheduled alpha, the control
// derivatives).
// Mach and alpha are located once per grid and Condition; the tables with
// the deflection axis held at 0 are built at construction (TableSlice), so
// a look-up at zero deflection is a 2-D blend with the same arithmetic.

#include <array>
#include <cstdint>
#include <limits>
#include <optional>

#include <Eigen/Dense>

#include "model/aero_uncertainty.h"
#include "model/air_data.h"
#include "model/constant_aero.h"
#include "model/table.h"

namespace rlvsim {

/// Control-surface deflections of the winged body [rad] (signs in the file comment).
struct SurfaceDeflections {
  double inner_left_elevon_rad = 0.0;   ///< [rad] positive trailing edge down
  double inner_right_elevon_rad = 0.0;  ///< [rad] positive trailing edge down
  double outer_left_elevon_rad = 0.0;   ///< [rad] positive trailing edge down
  double outer_right_elevon_rad = 0.0;  ///< [rad] positive trailing edge down
  double body_flap_rad = 0.0;           ///< [rad] positive trailing edge down
  double left_rudder_rad = 0.0;         ///< [rad] positive trailing edge left
  double right_rudder_rad = 0.0;        ///< [rad] positive trailing edge left
  double speed_brake_rad = 0.0;         ///< [rad] total flare of the split rudders, 0 = closed
};

/// Three longitudinal tables on the same axes.
struct LongitudinalTables {
  Table CL = Table::constant(0.0, "CL");  ///< [-] lift (stability axes)
  Table CD = Table::constant(0.0, "CD");  ///< [-] drag (stability axes)
  Table Cm = Table::constant(0.0, "Cm");  ///< [-] pitching moment about the MRC
};

/// Three lateral-directional tables on the same axes.
struct LateralTables {
  Table CY = Table::constant(0.0, "CY");  ///< [-] side force (body y = stability y)
  Table Cn = Table::constant(0.0, "Cn");  ///< [-] yawing moment, body axes, about the MRC
  Table Cl = Table::constant(0.0, "Cl");  ///< [-] rolling moment, body axes, about the MRC
};

/// Dispersion of each total coefficient (file comment).
struct WingedBodyAeroUncertainty {
  CoefficientUncertainty CL, CD, CS, Cl, Cm, Cn;
};

struct WingedBodyAeroParameters {
  double reference_area_m2 = 7.6;  ///< [m^2] S (1/5.7 Orbiter scale)  (reference_area_m2)
  double reference_span_m = 4.2;   ///< [m] b, lateral moments and p, r normalisation (reference_span_m)
  double reference_chord_m = 2.1;  ///< [m] c, pitching moment and q normalisation (reference_chord_m)
  /// [m] moment reference centre w.r.t. the nose tip, body axes; default 0.65 of
  /// the 6.5 m length (Shuttle data-book convention, an assumption) (mrc_body_m)
  Eigen::Vector3d mrc_body_m = Eigen::Vector3d(-4.225, 0.0, 0.0);
  double elevon_panel_share = 0.25;    ///< [-] k_e, share of each elevon in the Shuttle increment, (0, 1]
  double aileron_weight_outer = 0.5;   ///< [-] w_outer in da, [0, 1]
  double aileron_weight_inner = 0.5;   ///< [-] w_inner in da, [0, 1]
  double rudder_share = 0.5;           ///< [-] k_r, share of each rudder, (0, 1]
  double min_airspeed_m_s = 1.0;       ///< [m/s] floor of V in p b/2V, q c/2V, r b/2V, > 0

  LongitudinalTables basic;        ///< (mach, alpha_rad)
  LongitudinalTables elevon;       ///< increments (mach, alpha_rad, elevon_rad), whole Shuttle elevon
  LongitudinalTables body_flap;    ///< increments (mach, alpha_rad, bodyflap_rad)
  LongitudinalTables speed_brake;  ///< increments (mach, alpha_rad, speedbrake_rad)
  LateralTables lateral_basic;     ///< (mach, alpha_rad, beta_rad), beta >= 0
  LateralTables lateral_elevon_per_rad_beta;       ///< [1/rad] (mach, alpha_rad, elevon_rad)
  LateralTables lateral_speed_brake_per_rad_beta;  ///< [1/rad] (mach, alpha_rad, speedbrake_rad)
  LateralTables aileron_per_rad;   ///< [1/rad] (mach, alpha_rad, elevon_rad)
  LateralTables rudder_per_rad;    ///< [1/rad] (mach, alpha_rad, speedbrake_rad)
  Table Clp = Table::constant(0.0, "Clp");  ///< [-] per unit p b/2V, (mach)
  Table Clr = Table::constant(0.0, "Clr");  ///< [-] per unit r b/2V, (mach)
  Table Cnp = Table::constant(0.0, "Cnp");  ///< [-] per unit p b/2V, (mach)
  Table Cnr = Table::constant(0.0, "Cnr");  ///< [-] per unit r b/2V, (mach)
  Table Cmq = Table::constant(0.0, "Cmq");  ///< [-] per unit q c/2V, (mach, alpha_rad)
  WingedBodyAeroUncertainty uncertainty;    ///< [-] scale and offset per coefficient (uncertainty)
};

/// Where the tables are defined in attitude: the alpha range every table with
/// an alpha axis covers, and the largest |beta| of the sideslip axis (the
/// lateral tables are odd in beta). Outside it the coefficients are the
/// tables' edge values (clamp) or extrapolations: not data.
struct WingedBodyAeroEnvelope {
  double alpha_min_rad = -std::numeric_limits<double>::infinity();  ///< [rad]
  double alpha_max_rad = std::numeric_limits<double>::infinity();   ///< [rad]
  double beta_max_rad = std::numeric_limits<double>::infinity();    ///< [rad] of |beta|
};

/// Total coefficients of eq. 24-30.
struct WingedBodyAeroCoefficients {
  double CL = 0.0;  ///< [-] lift, stability axes
  double CD = 0.0;  ///< [-] drag, stability axes
  double CS = 0.0;  ///< [-] side force, stability (= body) y axis
  double Cl = 0.0;  ///< [-] rolling moment, body axes, about the MRC
  double Cm = 0.0;  ///< [-] pitching moment, body axes, about the MRC
  double Cn = 0.0;  ///< [-] yawing moment, body axes, about the MRC
};

struct WingedBodyAeroResult {
  WingedBodyAeroCoefficients coefficients;  ///< [-] moments about the MRC
  AeroLoads loads;                          ///< [N, N m] F_body, M about the CM
};

/// The longitudinal coefficients (or their slopes) of eq. 24, 25, 28 without the rate term.
struct WingedBodyLongitudinal {
  double CL = 0.0;  ///< [-] lift, stability axes
  double CD = 0.0;  ///< [-] drag, stability axes
  double Cm = 0.0;  ///< [-] pitching moment about the MRC
};

/// The lateral-directional coefficients of eq. 26, 29, 30 without the rate terms.
struct WingedBodyLateral {
  double CS = 0.0;  ///< [-] side force
  double Cn = 0.0;  ///< [-] yawing moment about the MRC
  double Cl = 0.0;  ///< [-] rolling moment about the MRC
};

/// Surface derivatives at zero deflections (for the control allocation):
/// the build-up is linear in da and dr, so the first two are table values.
struct SurfaceEffectiveness {
  double dCl_d_aileron_per_rad = 0.0;      ///< [1/rad] dCl/d(da) = Cl_da(M, alpha, 0)
  double dCn_d_rudder_per_rad = 0.0;       ///< [1/rad] dCn/d(dr) = Cn_dr(M, alpha, 0)
  /// [1/rad] dCm/d(speed brake) from the right at 0 (the flare opens from
  /// closed): the slope of the first speed-brake cell
  double dCm_d_speed_brake_per_rad = 0.0;
};

/// Pitching moment about the CM and its control derivatives at beta = 0 and
/// zero rates (for trimming the point-mass mode).
struct PitchControlDerivatives {
  double Cm_cm = 0.0;                    ///< [-] Cm about the CM
  double dCm_d_elevon_per_rad = 0.0;     ///< [1/rad] all four elevons moved together
  double dCm_d_body_flap_per_rad = 0.0;  ///< [1/rad]
  double CL = 0.0;                       ///< [-] at the given deflections
  double CD = 0.0;                       ///< [-] at the given deflections
};

class WingedBodyAero {
  /// The tables of one data file, looked up together (winged_body_aero.cpp):
  /// CL, CD, Cm of a longitudinal set, CY, Cn, Cl of a lateral one, Cmq alone.
  enum Group : std::size_t {
    kBasic, kElevon, kBodyFlap, kSpeedBrake, kLateralBasic, kLateralElevon, kLateralSpeedBrake, kAileron, kRudder,
    kPitchDamping, kGroupCount
  };

 public:
  /// One flight condition (Mach, alpha) shared by several calls: the
  /// locations of Mach and alpha on each table grid and the last look-up of
  /// each data file (with its deflection), each done on first use, so that
  /// calls at one condition (the loads, the trim at zero deflections, the
  /// control derivatives) do not repeat them. Calls taking a Condition
  /// return bit for bit what their (mach, alpha) versions return. It is
  /// written by the calls: one per condition and thread (used with another
  /// model, it forgets what it held).
  class Condition {
   public:
    Condition(double mach, double alpha_rad) : mach_(mach), alpha_rad_(alpha_rad) {}
    double mach() const { return mach_; }
    double alpha_rad() const { return alpha_rad_; }

   private:
    friend class WingedBodyAero;
    /// A group's tables at one deflection (its bits: -0 and +0 are kept apart).
    struct Memo {
      std::uint64_t x2_bits = 0;
      bool valid = false;
      std::array<double, 3> values{};
    };
    double mach_ = 0.0, alpha_rad_ = 0.0;
    const WingedBodyAero* model_ = nullptr;  ///< whose tables where_ and memo_ hold (reset on another model)
    std::array<std::array<AxisLocation, 2>, kGroupCount> where_{};
    std::array<bool, kGroupCount> found_{};
    std::array<Memo, kGroupCount> memo_{};
  };

  /// Validates the parameters and every table's axes; throws
  /// std::invalid_argument naming the table or parameter.
  explicit WingedBodyAero(WingedBodyAeroParameters parameters);

  /// Coefficients of eq. 24-30 (moments about the MRC).
  WingedBodyAeroCoefficients coefficients(const AirData& air, const Eigen::Vector3d& omega_air_body_rad_s,
                                          const SurfaceDeflections& deflections) const;

  /// Coefficients and loads (eq. 23, 28-30); cm_body_m: centre of mass w.r.t.
  /// the nose tip [m], body axes.
  WingedBodyAeroResult evaluate(const AirData& air, const Eigen::Vector3d& omega_air_body_rad_s,
                                const SurfaceDeflections& deflections,
                                const Eigen::Vector3d& cm_body_m) const;

  /// Cm about the CM and its derivatives w.r.t. the elevons (all four
  /// together) and the body flap: the tables' central slopes
  /// (Table::central_slope: exact inside a cell, since the tables are linear
  /// there; at a breakpoint the mean of the two cells' slopes; at a clamped
  /// edge half the slope), i.e. the limit of a central difference.
  PitchControlDerivatives pitch_control(double mach, double alpha_rad, const SurfaceDeflections& deflections,
                                        const Eigen::Vector3d& cm_body_m) const;
  /// The derivatives of pitch_control() alone (Cm_cm, CL, CD left at 0):
  /// no build-up, a few table look-ups.
  PitchControlDerivatives pitch_control_slopes(double mach, double alpha_rad, const SurfaceDeflections& deflections,
                                               const Eigen::Vector3d& cm_body_m) const;
  /// Aileron, rudder and speed-brake derivatives at zero deflections.
  SurfaceEffectiveness surface_effectiveness(double mach, double alpha_rad) const;

  /// Eq. 24, 25, 28 without the q term (the basic and increment tables only).
  WingedBodyLongitudinal longitudinal(double mach, double alpha_rad, const SurfaceDeflections& d) const;
  /// Eq. 26, 29, 30 without the p and r terms.
  WingedBodyLateral lateral(double mach, double alpha_rad, double beta_rad, const SurfaceDeflections& d) const;

  /// The same at a shared Condition: its Mach and alpha (evaluate() takes
  /// only beta, airspeed and dynamic pressure from air).
  WingedBodyAeroResult evaluate(Condition& at, const AirData& air, const Eigen::Vector3d& omega_air_body_rad_s,
                                const SurfaceDeflections& deflections, const Eigen::Vector3d& cm_body_m) const;
  WingedBodyLongitudinal longitudinal(Condition& at, const SurfaceDeflections& d) const;
  WingedBodyLateral lateral(Condition& at, double beta_rad, const SurfaceDeflections& d) const;
  PitchControlDerivatives pitch_control_slopes(Condition& at, const SurfaceDeflections& deflections,
                                               const Eigen::Vector3d& cm_body_m) const;
  SurfaceEffectiveness surface_effectiveness(Condition& at) const;

  const WingedBodyAeroParameters& parameters() const { return p_; }
  /// The attitude range of the tables (intersection over every table with an
  /// alpha_rad or beta_rad axis; unbounded without one).
  const WingedBodyAeroEnvelope& envelope() const { return envelope_; }

 private:
  /// Look-up sharing, fixed at construction: the group whose (mach, alpha)
  /// axes a group shares (itself if none before it), which of its tables can
  /// use its located coordinates (same axes as its first table), and those
  /// tables with the deflection axis held at 0 (TableSlice: the trim, L/D
  /// and control derivatives are all at zero deflections).
  struct LookupPlan {
    std::array<std::size_t, kGroupCount> family{};
    std::array<std::array<bool, 3>, kGroupCount> located{};
    std::array<std::array<std::optional<TableSlice>, 3>, kGroupCount> at_zero{};
    /// Every located table of the group has its slice at zero.
    std::array<bool, kGroupCount> all_at_zero{};
  };
  std::array<const Table*, 3> group_tables(Group g) const;
  void plan_lookups();
  /// The slices at 0 of group g's located tables (LookupPlan::at_zero).
  void plan_zero_slices(Group g);
  /// Makes `ma` hold this model's locations and look-ups (Condition::model_).
  void adopt(Condition& ma) const;
  const std::array<AxisLocation, 2>& mach_alpha(Condition& ma, Group g) const;
  /// Table c of group g at (mach, alpha[, x2]).
  double lookup_one(Group g, std::size_t c, Condition& ma, double x2) const;
  /// The group's tables at (mach, alpha[, x2]); a missing (null) table gives 0.
  std::array<double, 3> lookup_group(Group g, Condition& ma, double x2) const;
  /// Slope of table c of group g along its axis 2 at (mach, alpha, x2): central or from the right.
  double slope_one(Group g, std::size_t c, Condition& ma, double x2, bool central) const;
  /// Central slopes along the deflection axis of a longitudinal group (times the dispersion scales).
  WingedBodyLongitudinal central_slopes(Group g, Condition& ma, double delta) const;

  /// Coefficients with the rates already normalised (p b/2V, q c/2V, r b/2V).
  WingedBodyAeroCoefficients build_up(Condition& ma, double beta_rad, double p_hat, double q_hat, double r_hat,
                                      const SurfaceDeflections& d) const;
  WingedBodyAeroCoefficients coefficients(Condition& ma, const AirData& air, const Eigen::Vector3d& omega_air_body_rad_s,
                                          const SurfaceDeflections& deflections) const;
  /// d(Cm about the CM)/d(delta) from the slopes of CL, CD, Cm about the MRC.
  double pitch_moment_slope_about_cm(double alpha_rad, const WingedBodyLongitudinal& slope,
                                     const Eigen::Vector3d& cm_body_m) const;
  /// Cm about the CM at beta = 0, zero rates.
  double cm_about_cm(double mach, double alpha_rad, const SurfaceDeflections& d,
                     const Eigen::Vector3d& cm_body_m, double* CL, double* CD) const;

  WingedBodyAeroParameters p_;
  WingedBodyAeroEnvelope envelope_;
  LookupPlan plan_;
};

}  // namespace rlvsim
