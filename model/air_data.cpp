#include "model/air_data.h"

#include <algorithm>
#include <cmath>

#include "model/rotation.h"

namespace rlvsim {

AirData air_data_from_body_velocity(const Eigen::Vector3d& v_air_body, double density_kg_m3,
                                    double speed_of_sound_m_s) {
  AirData d;
  d.airspeed_m_s = v_air_body.norm();
  if (d.airspeed_m_s > 0.0) {
    d.alpha_rad = std::atan2(v_air_body.z(), v_air_body.x());
    d.beta_rad = std::asin(std::clamp(v_air_body.y() / d.airspeed_m_s, -1.0, 1.0));
  }
  d.mach = speed_of_sound_m_s > 0.0 ? d.airspeed_m_s / speed_of_sound_m_s : 0.0;
  d.dynamic_pressure_Pa = 0.5 * density_kg_m3 * d.airspeed_m_s * d.airspeed_m_s;
  return d;
}

Eigen::Matrix3d C_body_to_stability(double alpha_rad) { return frame_rotation(2, -alpha_rad); }

Eigen::Matrix3d C_body_to_wind(double alpha_rad, double beta_rad) {
  return frame_rotation(3, beta_rad) * frame_rotation(2, -alpha_rad);
}

}  // namespace rlvsim
