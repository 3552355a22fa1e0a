#include "sim/core/rigid_body_blocks.h"

#include <cmath>

namespace rlvsim {

namespace {
double tolerance_for(const SimConfig& c, const std::string& block, double fallback) {
  const auto it = c.absolute_tolerance.find(block);
  return it == c.absolute_tolerance.end() ? fallback : it->second;
}
}  // namespace

RigidBodyBlocks add_rigid_body_blocks(StateLayout& layout, const SimConfig& c) {
  RigidBodyBlocks b;
  b.position_eci = layout.add_block("position_eci", 3, "m", tolerance_for(c, "position_eci", kAbsTolPosition_m));
  b.velocity_eci = layout.add_block("velocity_eci", 3, "m/s", tolerance_for(c, "velocity_eci", kAbsTolVelocity_m_s));
  b.q_eci_to_body = layout.add_block("q_eci_to_body", 4, "1", tolerance_for(c, "q_eci_to_body", kAbsTolQuaternion));
  b.omega_body = layout.add_block("omega_body", 3, "rad/s", tolerance_for(c, "omega_body", kAbsTolOmega_rad_s));
  b.mass = layout.add_block("mass", 1, "kg", tolerance_for(c, "mass", kAbsTolMass_kg));
  return b;
}

PointMassBlocks add_point_mass_blocks(StateLayout& layout, const SimConfig& c) {
  PointMassBlocks b;
  b.position_eci = layout.add_block("position_eci", 3, "m", tolerance_for(c, "position_eci", kAbsTolPosition_m));
  b.velocity_eci = layout.add_block("velocity_eci", 3, "m/s", tolerance_for(c, "velocity_eci", kAbsTolVelocity_m_s));
  b.mass = layout.add_block("mass", 1, "kg", tolerance_for(c, "mass", kAbsTolMass_kg));
  return b;
}

Quaternion read_rigid_body_state(const RigidBodyBlocks& b, double t, std::span<const double> y, FlightSignals& s) {
  s.t = t;
  s.r_eci = b.position_eci.vec<3>(y);
  s.v_eci = b.velocity_eci.vec<3>(y);
  const Quaternion q_raw = b.q_eci_to_body.vec<4>(y);
  s.q_eci_to_body = q_raw / q_raw.norm();
  s.omega_body = b.omega_body.vec<3>(y);
  s.mass_kg = b.mass.scalar(y);
  return q_raw;
}

bool all_finite(std::span<const double> v) {
  for (double d : v) {
    if (!std::isfinite(d)) return false;
  }
  return true;
}

}  // namespace rlvsim
