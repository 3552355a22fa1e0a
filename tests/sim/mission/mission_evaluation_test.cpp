// MissionSystem's reduced evaluations (sim/mission/mission_system.h Evaluation) against
// the full one, along the whole default mission (config/wbrv/mission.json,
// lift-off to touch down, the integrator and settings of the job):
//   - at every right-hand side: the derivatives of kDerivatives (no output-only
//     Euler angles) are those of kOutput, bit for bit;
//   - at every root-function call: every searched g-value of
//     event_functions() (kEventStates, or kEvents while an actuator is
//     saturated) is that of a kOutput evaluation, bit for bit; and the
//     mission g-functions of kEvents (no stack aero loads at the achieved
//     deflections) and the actuator commands the release guards read are
//     those of kOutput, in the stacked phases and after separation alike.
// Bit for bit, not within a tolerance: the reduced evaluations skip work, they
// must not change a value (the mission's HDF5 output is compared the same way).
// Also: the actuator values held in place reject more than their capacity.

#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/mission/mission_events.h"
#include "sim/mission/mission_system.h"
#include "sim/config/sim_config.h"
#include "solvers/integrator.h"
#include "tests/same_bits.h"

namespace {

using rlvsim::MissionSignals;
using rlvsim::MissionSystem;

/// The same bits (NaN included: a NaN g would be NaN in both).
using rlvsim::test::same_bits;

/// Integrates the mission and compares the evaluations at every call.
class CheckedMission final : public rlvsim::OdeSystem {
 public:
  explicit CheckedMission(MissionSystem& mission) : mission_(mission) {}

  std::size_t size() const override { return mission_.size(); }
  std::vector<double> absolute_tolerances() const override { return mission_.absolute_tolerances(); }
  const std::vector<rlvsim::EventSpec>& events() const override { return mission_.events(); }
  bool event_enabled(std::size_t i) const override { return mission_.event_enabled(i); }
  rlvsim::EventAction handle_event(std::size_t i, double t, std::span<double> y) override {
    return mission_.handle_event(i, t, y);
  }
  std::string diagnose(double t, std::span<const double> y) const override { return mission_.diagnose(t, y); }

  rlvsim::RhsStatus rhs(double t, std::span<const double> y, std::span<double> ydot) const override {
    const rlvsim::RhsStatus status = mission_.rhs(t, y, ydot);  // kDerivatives
    std::vector<double> full(ydot.size());
    MissionSignals s;
    mission_.evaluate(t, y, s, full, MissionSystem::Evaluation::kOutput);
    for (std::size_t i = 0; i < full.size(); ++i) {
      if (!same_bits(full[i], ydot[i])) ++derivative_mismatches;
    }
    ++rhs_calls;
    return status;
  }

  void event_functions(double t, std::span<const double> y, std::span<double> g) const override {
    mission_.event_functions(t, y, g);  // event_evaluation(): kEventStates or kEvents
    // What the integrator searches must be the full evaluation's bits.
    std::vector<double> g_full(g.size());
    mission_.event_functions(t, y, g_full, MissionSystem::Evaluation::kOutput);
    for (std::size_t i = 0; i < g.size(); ++i) {
      if (mission_.event_enabled(i) && !same_bits(g[i], g_full[i])) ++event_mismatches;
    }
    // kEvents (the chain without the stack's loads), whichever path was taken:
    // its mission g-functions, searched or not, and its commands.
    MissionSignals reduced, full;
    mission_.evaluate(t, y, reduced, {}, MissionSystem::Evaluation::kEvents);
    mission_.evaluate(t, y, full, {}, MissionSystem::Evaluation::kOutput);
    std::vector<double> g_reduced(rlvsim::kMissionEventCount), g_mission_full(rlvsim::kMissionEventCount);
    rlvsim::mission_event_functions(mission_.models(), mission_.mode(), t, reduced, g_reduced);
    rlvsim::mission_event_functions(mission_.models(), mission_.mode(), t, full, g_mission_full);
    for (std::size_t i = 0; i < g_mission_full.size(); ++i) {
      if (!same_bits(g_reduced[i], g_mission_full[i])) ++event_mismatches;
    }
    REQUIRE(reduced.actuator_command_rad.size() == full.actuator_command_rad.size());
    for (std::size_t k = 0; k < full.actuator_command_rad.size(); ++k) {
      if (!same_bits(reduced.actuator_command_rad[k], full.actuator_command_rad[k])) ++command_mismatches;
    }
    (rlvsim::stack_attached(mission_.mode().phase) ? stacked_event_calls : winged_event_calls)++;
    (mission_.event_evaluation() == MissionSystem::Evaluation::kEvents ? chain_event_calls : state_event_calls)++;
  }

  mutable long rhs_calls = 0, stacked_event_calls = 0, winged_event_calls = 0, chain_event_calls = 0, state_event_calls = 0;
  mutable long derivative_mismatches = 0, event_mismatches = 0, command_mismatches = 0;

 private:
  MissionSystem& mission_;
};

class NoOutput final : public rlvsim::OutputSink {
 public:
  void on_output(double, std::span<const double>) override {}
  void on_event(const std::string&, double, std::span<const double>) override {}
};

}  // namespace

TEST_CASE("the derivatives' and the events' evaluations give the full evaluation's values bit for bit, lift-off to touch down") {
  const rlvsim::SimConfig config = rlvsim::load_config_file(std::string(RLVSIM_SOURCE_DIR) + "/config/wbrv/mission.json");
  MissionSystem mission(config);
  CheckedMission checked(mission);
  std::vector<double> y = mission.initial_state();
  NoOutput sink;
  const rlvsim::RunResult r = rlvsim::make_integrator(config.solver)->integrate(checked, 0.0, y, config.stop.time_s, sink);
  INFO(r.message);
  REQUIRE(r.success);
  CHECK(mission.mode().phase == rlvsim::MissionPhase::kLanded);
  // Both branches of Evaluation::kEvents were exercised (thousands of calls each).
  CHECK(checked.stacked_event_calls > 1000);
  CHECK(checked.winged_event_calls > 1000);
  CHECK(checked.rhs_calls > 10000);
  // Both event evaluations were exercised: kEvents on the pad and while an
  // actuator is saturated (the mission has some 20 rate- and position-limit
  // episodes, tens to hundreds of calls each), kEventStates the rest.
  CHECK(checked.chain_event_calls > 100);
  CHECK(checked.state_event_calls > 10000);
  MESSAGE("root-function calls: " << checked.chain_event_calls << " with the command chain, "
                                  << checked.state_event_calls << " from the state");
  CHECK(checked.derivative_mismatches == 0);
  CHECK(checked.event_mismatches == 0);
  CHECK(checked.command_mismatches == 0);
}

TEST_CASE("actuator values are held in place up to their capacity and reject more") {
  rlvsim::ActuatorValues v;
  v.assign(13, 0.25);  // the WBRV bank (config/wbrv/actuators.json)
  CHECK(v.size() == 13);
  const std::span<const double> s = v;
  CHECK(s.size() == 13);
  CHECK(s[12] == 0.25);
  v[3] = -1.0;
  CHECK(std::span<const double>(v)[3] == -1.0);
  v.assign(rlvsim::ActuatorValues::kCapacity, 0.0);
  CHECK(v.size() == rlvsim::ActuatorValues::kCapacity);
  CHECK_THROWS_AS(v.assign(rlvsim::ActuatorValues::kCapacity + 1, 0.0), std::length_error);
}
