#include "model/staged_propulsion.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "model/table_source.h"

namespace rlvsim {

StagedPropulsion::StagedPropulsion(StagedPropulsionParameters parameters) : p_(std::move(parameters)) {
  if (p_.stages.empty()) throw std::invalid_argument("staged propulsion: no stage");
  if (!(p_.isp_reference_gravity_m_s2 > 0.0)) {
    throw std::invalid_argument("staged propulsion: isp_reference_gravity_m_s2 must be positive, got " +
                                format_number(p_.isp_reference_gravity_m_s2));
  }
  for (std::size_t k = 0; k < p_.stages.size(); ++k) {
    const RocketStageParameters& s = p_.stages[k];
    const std::string who = "staged propulsion: stage " + std::to_string(k) + " (" + s.name + "): ";
    if (!(s.thrust_N > 0.0)) throw std::invalid_argument(who + "thrust_N must be positive, got " + format_number(s.thrust_N));
    if (!(s.isp_s > 0.0)) throw std::invalid_argument(who + "isp_s must be positive, got " + format_number(s.isp_s));
    if (!(s.ignition_delay_s >= 0.0)) {
      throw std::invalid_argument(who + "ignition_delay_s must be >= 0, got " + format_number(s.ignition_delay_s));
    }
    if (k == 0 && s.ignition_delay_s != 0.0) {
      throw std::invalid_argument(who + "the first stage ignites at t = 0: ignition_delay_s must be 0");
    }
    if (s.mass_properties.key != MassPropertiesKey::kMass) {
      throw std::invalid_argument(who + s.mass_properties.table.source + ": the mass properties must be keyed on mass");
    }
    if (s.mass_properties.table.mass_kg.size() < 2) {
      throw std::invalid_argument(who + s.mass_properties.table.source +
                                  ": needs at least 2 rows (ignition and burnout)");
    }
    stages_.emplace_back(s.mass_properties);  // validates the table
    const auto& m = s.mass_properties.table.mass_kg;
    ignition_mass_kg_.push_back(*std::max_element(m.begin(), m.end()));
    burnout_mass_kg_.push_back(*std::min_element(m.begin(), m.end()));
    mass_flow_kg_s_.push_back(s.thrust_N / (s.isp_s * p_.isp_reference_gravity_m_s2));
    if (k > 0 && ignition_mass_kg_[k] > burnout_mass_kg_[k - 1]) {
      throw std::invalid_argument(who + "ignition mass " + format_number(ignition_mass_kg_[k]) +
                                  " kg exceeds the previous stage's burnout mass " +
                                  format_number(burnout_mass_kg_[k - 1]) + " kg");
    }
  }
}

double StagedPropulsion::burn_time_s(std::size_t k) const {
  return (ignition_mass_kg_.at(k) - burnout_mass_kg_.at(k)) / mass_flow_kg_s_.at(k);
}

Eigen::Vector3d StagedPropulsion::thrust_body_N(std::size_t k, bool firing) const {
  return firing ? Eigen::Vector3d(p_.stages.at(k).thrust_N, 0.0, 0.0) : Eigen::Vector3d::Zero();
}

double StagedPropulsion::mass_rate_kg_s(std::size_t k, bool firing) const {
  return firing ? -mass_flow_kg_s_.at(k) : 0.0;
}

MassPropertiesState StagedPropulsion::mass_properties(std::size_t k, double mass_kg) const {
  return stages_.at(k).evaluate(0.0, mass_kg);
}

MassPropertiesRates StagedPropulsion::mass_properties_rates(std::size_t k, double mass_kg, bool firing) const {
  return stages_.at(k).rates(0.0, mass_kg, mass_rate_kg_s(k, firing));
}

}  // namespace rlvsim
