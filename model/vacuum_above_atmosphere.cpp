#include "model/vacuum_above_atmosphere.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace rlvsim {

VacuumAboveAtmosphere::VacuumAboveAtmosphere(std::unique_ptr<Atmosphere> inner, double ceiling_m)
    : inner_(std::move(inner)), ceiling_m_(ceiling_m) {
  if (!inner_) throw std::invalid_argument("VacuumAboveAtmosphere: no inner atmosphere model");
  if (!std::isfinite(ceiling_m_)) throw std::invalid_argument("VacuumAboveAtmosphere: ceiling must be finite");
}

AtmosphereState VacuumAboveAtmosphere::at(double altitude_m) const {
  if (altitude_m > ceiling_m_) return AtmosphereState{};
  return inner_->at(altitude_m);
}

}  // namespace rlvsim
