#pragma once
// VacuumAboveAtmosphere: any atmosphere model, with vacuum (every field 0)
// above a ceiling altitude.
//
// This is how simulations that implement only the lower U.S. Standard
// Atmosphere 1976 (0-86 km; report section 1.2.1) behave above it: the NESC
// two-stage rocket README (All_models/two-stage_package/README.html, section
// "Atmosphere model") warns of "the lack of atmospheric data above 86 km", and
// the sim_04 and sim_05 reference data of NESC check case 17 report zero
// density, pressure, temperature and speed of sound there.
//
//   at(h) = inner.at(h)        for h <= ceiling_m
//         = AtmosphereState{}  (all 0) for h > ceiling_m
// With speed of sound 0, model/air_data.h reports Mach 0 and q = 0.
// The state jumps at the ceiling (by the inner model's density there,
// 7e-6 kg/m^3 at 86 km); the integrator steps across it like any
// discontinuity of a model in the state.
//
// Parameters: the inner model; ceiling_m [m] (config /atmosphere/vacuum_above_m).
// at() is const and thread-safe if the inner model's is.

#include <memory>

#include "model/atmosphere.h"

namespace rlvsim {

class VacuumAboveAtmosphere : public Atmosphere {
 public:
  /// Throws std::invalid_argument for a null inner model or a non-finite ceiling.
  VacuumAboveAtmosphere(std::unique_ptr<Atmosphere> inner, double ceiling_m);
  AtmosphereState at(double altitude_m) const override;
  double ceiling_m() const { return ceiling_m_; }

 private:
  std::unique_ptr<Atmosphere> inner_;
  double ceiling_m_;  ///< [m] geometric altitude above which the air is vacuum
};

}  // namespace rlvsim
