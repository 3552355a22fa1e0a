#pragma once
// StagedPropulsion: the stages of a multi-stage rocket, each a constant-thrust
// engine burning until its propellant is gone, and the mass properties of the
// vehicle while that stage is the bottom one (NESC check case 17,
// twostage_prop.dml and twostage_inertia.dml).
//
// Sequence (the DML README's "simple switching logic"): stage 0 ignites at
// t = 0; stage k burns until the vehicle's mass reaches the stage's burnout
// mass (propellant depleted); after a coast of ignition_delay_s of stage k+1,
// stage k's structure is dropped (the mass jumps to stage k+1's ignition mass)
// and stage k+1 ignites. No two stages burn at once. The caller holds the
// discrete mode (stage index, firing or not) and changes it only at the
// events that locate burnout and separation; this class is stateless.
//
// Equations, for stage k:
//   thrust      F_body = [T_k, 0, 0] when firing (along body x, through the
//               CM: twostage_prop.dml has zero thrust moments), else 0
//   mass flow   mdot_k = T_k / (Isp_k g0)   (twostage_prop.dml "massDot",
//               g0 = isp_reference_gravity_m_s2, 9.8066 there)
//               dm/dt = -mdot_k when firing, else 0
//   burn time   (m_ignition,k - m_burnout,k) / mdot_k
//   mass properties: MassProperties keyed on the mass (model/mass_properties.h),
//               linear in the mass between the table's rows; a two-row table
//               (full, empty) is twostage_inertia.dml's linear interpolation
//               in the fuel fraction. Ignition mass = the table's largest
//               mass, burnout mass = its smallest.
//   inertia rate dI/dt = (dI/dm) dm/dt from the same table (for the
//               variable-mass term of the angular equation, sim/generic/six_dof_system.h).
//
// Parameters (StagedPropulsionParameters, config /vehicle/staged_propulsion,
// sim/config/sim_config.h), SI units:
//   isp_reference_gravity_m_s2 > 0     g0 in mdot = T / (Isp g0)
//   stages[k]: name; thrust_N > 0; isp_s > 0; mass properties (key mass, at
//     least 2 rows); mrc_body_m, the aerodynamic moment reference centre of
//     the vehicle while stage k is the bottom stage [m, body axes from the
//     body reference point]; ignition_delay_s >= 0, the coast from stage
//     k-1's burnout to stage k's separation and ignition (must be 0 for stage 0).
// Construction throws std::invalid_argument naming the stage when: there is
// no stage; a value is out of range; a table is not keyed on mass or has one
// row; a stage's ignition mass exceeds the previous stage's burnout mass.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "model/mass_properties.h"

namespace rlvsim {

struct RocketStageParameters {
  std::string name;
  double thrust_N = 0.0;         ///< [N] constant while firing
  double isp_s = 0.0;            ///< [s] specific impulse
  MassPropertiesParameters mass_properties;  ///< key mass; the vehicle with this stage at the bottom
  Eigen::Vector3d mrc_body_m = Eigen::Vector3d::Zero();  ///< [m] aero moment reference centre
  double ignition_delay_s = 0.0;  ///< [s] coast after the previous stage's burnout
};

struct StagedPropulsionParameters {
  double isp_reference_gravity_m_s2 = 9.80665;  ///< [m/s^2] g0
  std::vector<RocketStageParameters> stages;
};

class StagedPropulsion {
 public:
  explicit StagedPropulsion(StagedPropulsionParameters parameters);

  std::size_t stages() const { return stages_.size(); }
  const std::string& name(std::size_t k) const { return p_.stages.at(k).name; }
  double ignition_mass_kg(std::size_t k) const { return ignition_mass_kg_.at(k); }
  double burnout_mass_kg(std::size_t k) const { return burnout_mass_kg_.at(k); }
  /// [kg/s] propellant flow while stage k fires.
  double mass_flow_kg_s(std::size_t k) const { return mass_flow_kg_s_.at(k); }
  /// [s] burn time of stage k.
  double burn_time_s(std::size_t k) const;
  double ignition_delay_s(std::size_t k) const { return p_.stages.at(k).ignition_delay_s; }
  const Eigen::Vector3d& mrc_body_m(std::size_t k) const { return p_.stages.at(k).mrc_body_m; }

  /// [N] thrust in body axes of stage k.
  Eigen::Vector3d thrust_body_N(std::size_t k, bool firing) const;
  /// [kg/s] dm/dt (<= 0).
  double mass_rate_kg_s(std::size_t k, bool firing) const;
  /// Mass properties of the vehicle with stage k at the bottom, at mass m.
  MassPropertiesState mass_properties(std::size_t k, double mass_kg) const;
  /// Their rates at mass m, for dm/dt = mass_rate_kg_s(k, firing).
  MassPropertiesRates mass_properties_rates(std::size_t k, double mass_kg, bool firing) const;

  const StagedPropulsionParameters& parameters() const { return p_; }

 private:
  StagedPropulsionParameters p_;
  std::vector<MassProperties> stages_;
  std::vector<double> ignition_mass_kg_, burnout_mass_kg_, mass_flow_kg_s_;
};

}  // namespace rlvsim
