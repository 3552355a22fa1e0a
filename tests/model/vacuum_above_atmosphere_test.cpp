// Validates VacuumAboveAtmosphere: the inner model's state up to the ceiling
// and vacuum (every field exactly 0) above it, as the NESC case 17 reference
// tools sim_04 and sim_05 report above 86 km. Truth: the inner US 1976 model
// itself (model/us1976_atmosphere.h), compared exactly.

#include "model/vacuum_above_atmosphere.h"

#include <doctest/doctest.h>

#include <limits>
#include <memory>
#include <stdexcept>

#include "model/us1976_atmosphere.h"

namespace rlvsim {

TEST_CASE("the atmosphere is the inner model's up to the ceiling and vacuum above") {
  const US1976Atmosphere us1976{US1976AtmosphereConfig{}};
  const VacuumAboveAtmosphere a(std::make_unique<US1976Atmosphere>(US1976AtmosphereConfig{}), 86000.0);
  CHECK(a.ceiling_m() == 86000.0);
  for (double h : {0.0, 11000.0, 50000.0, 86000.0}) {
    INFO("h = " << h);
    CHECK(a.at(h).density_kg_m3 == us1976.at(h).density_kg_m3);
    CHECK(a.at(h).pressure_Pa == us1976.at(h).pressure_Pa);
    CHECK(a.at(h).temperature_K == us1976.at(h).temperature_K);
    CHECK(a.at(h).speed_of_sound_m_s == us1976.at(h).speed_of_sound_m_s);
  }
  CHECK(a.at(86000.0).density_kg_m3 > 0.0);
  for (double h : {86000.001, 96000.0, 250000.0}) {
    INFO("h = " << h);
    const AtmosphereState s = a.at(h);
    CHECK(s.density_kg_m3 == 0.0);
    CHECK(s.pressure_Pa == 0.0);
    CHECK(s.temperature_K == 0.0);
    CHECK(s.speed_of_sound_m_s == 0.0);
    CHECK(s.viscosity_Pa_s == 0.0);
  }
}

TEST_CASE("a missing inner model or a non-finite ceiling is refused") {
  CHECK_THROWS_AS(VacuumAboveAtmosphere(nullptr, 86000.0), std::invalid_argument);
  CHECK_THROWS_AS(VacuumAboveAtmosphere(std::make_unique<US1976Atmosphere>(US1976AtmosphereConfig{}),
                                        std::numeric_limits<double>::infinity()),
                  std::invalid_argument);
}

}  // namespace rlvsim
