#pragma once
// DavemlVehicleSystem: a rigid vehicle whose forces, moments, mass and
// inertia come from DAVE-ML models (model/daveml_model.h) loaded by file name
// and wired to the simulation's signals by name (sim/daveml/
// daveml_vehicle_config.h), flown over the rotating Earth with the verified
// blocks of sim/core: the same state layout, frames, geodesy, gravity,
// atmosphere and equations of motion as SixDofSystem.
//
// Evaluation order of rhs() (pure, const):
//   1. rigid-body state (sim/core/rigid_body_blocks.h)
//   2. FlightEnvironment::evaluate: frames, geodetic position, v_ned, Euler
//      angles, atmosphere, air data, gravitation
//   3. the models in config order; each input from a simulation signal
//      (SI value / SI per model unit), an earlier model's variable, a
//      constant or a time schedule
//   4. loads about the moment reference centre (MRC): coefficient loads
//      F = C q S, (L, M, N) = (Cl b, Cm c, Cn b) q S, plus the force models
//   5. transfer to the CM: M_cm = M_mrc - r_cm_wrt_mrc x F (the CM position
//      from the mass-properties model)
//   6. derivatives: eq. 8 (translation in ECI), eq. 11, eq. 27, dm/dt = 0
//      (the mass block holds the model's mass, set at t = 0), and each model
//      state's derivative variable (config "states": a named block after the
//      rigid-body blocks, in its input's file unit).
//
// Simulation signals (SI; a model input converts them to its file unit):
//   true_airspeed [m/s], equivalent_airspeed [m/s] (V sqrt(rho / 1.225)),
//   alpha, beta [rad], mach [-], dynamic_pressure [Pa], altitude [m]
//   (geodetic), latitude, longitude [rad] (geodetic), roll, pitch, yaw [rad]
//   (3-2-1 w.r.t. NED), p, q, r [rad/s] (body rates w.r.t. ECI).
//
// Trim (config "trim"): Newton iteration on two constant model inputs and
// the initial pitch angle until the airspeed rate, the altitude acceleration
// d^2h/dt^2 and the pitch acceleration vanish at t = 0 (section "trim" of
// docs/daveml.md). The rates of airspeed and altitude rate are central
// differences along the state derivative, so they include the rotating,
// curved Earth exactly as the run integrates it.
//
// Discontinuities: every schedule time is a discontinuity_times() entry (the
// integrator stops and restarts there, as SUNDIALS' cvDisc_dns does). Every
// order relation of the models' MathML (DavemlModel::relations(): the
// conditions of piecewise switches, such as F16_prop.dml's afterburner
// threshold) is an event whose crossing restarts the integrator, so no step
// straddles a switch. DAVE-ML limits (minValue/maxValue, table holds) are
// continuous and need none. "ground_impact" stops the run when
// stop.ground_altitude_m is set.

#include <memory>
#include <vector>

#include "model/daveml_model.h"
#include "model/rigid_body.h"
#include "sim/core/flight_environment.h"
#include "sim/core/recordable_system.h"
#include "sim/core/rigid_body_blocks.h"
#include "sim/daveml/daveml_vehicle_config.h"

namespace rlvsim {

class DavemlVehicleSystem : public RecordableSystem {
 public:
  /// Loads the models and resolves every name (ConfigError naming the JSON
  /// path for an unknown signal, model or variable, or an unset input), then
  /// trims if the config asks for it.
  explicit DavemlVehicleSystem(const DavemlVehicleConfig& config);

  // RecordableSystem: the core signals of sim/core/core_signals.h.
  std::vector<double> initial_state() const override;
  const StateLayout& layout() const override { return layout_; }
  std::vector<SignalSpec> signal_specs() const override;
  void signal_row(double t, std::span<const double> y, std::span<double> row) const override;

  // OdeSystem.
  std::size_t size() const override { return layout_.size(); }
  /// The documented evaluation order; kFatal on a non-finite derivative.
  RhsStatus rhs(double t, std::span<const double> y, std::span<double> ydot) const override;
  /// The schedule times of every input, sorted, each once.
  std::vector<double> discontinuity_times() const override;
  std::vector<double> absolute_tolerances() const override { return layout_.absolute_tolerances(); }
  /// "ground_impact" (altitude - stop.ground_altitude_m, falling: stop), if
  /// configured; then one "<model>.<varID>@<line>" per order relation of the
  /// models (DavemlModel::relations(): g = a - b, either direction), whose
  /// crossing switches a piecewise: the integrator restarts there.
  const std::vector<EventSpec>& events() const override { return events_; }
  bool event_enabled(std::size_t i) const override {
    return i > 0 || config_.sim.stop.ground_altitude_m.has_value();
  }
  void event_functions(double t, std::span<const double> y, std::span<double> g) const override;
  EventAction handle_event(std::size_t i, double, std::span<double>) override {
    return i == 0 ? EventAction::kStop : EventAction::kResetState;
  }

  /// Every flight signal at (t, y) (loads included).
  FlightSignals flight_signals(double t, std::span<const double> y) const;
  /// Value of a model variable at (t, y), in the model's units.
  double model_value(double t, std::span<const double> y, const std::string& model,
                     const std::string& var) const;
  /// The trimmed constants and pitch (after construction with "trim").
  struct TrimResult {
    double control[2] = {0.0, 0.0};  ///< model units
    double pitch_rad = 0.0;
    double residual = 0.0;   ///< max |residual| solved for, last iteration (SI)
    bool saturated = false;  ///< a control saturated and gave up its residual
    int iterations = 0;
  };
  const TrimResult& trim_result() const { return trim_; }

 private:
  struct Binding {
    DavemlInputSource::Kind kind = DavemlInputSource::Kind::kConstant;
    std::size_t input = 0;                ///< variable index in this model
    int signal = 0;                       ///< kSignal
    double si_per_unit = 1.0;             ///< kSignal
    std::size_t model = 0, variable = 0;  ///< kModelOutput
    double value = 0.0;                   ///< kConstant
    std::vector<std::array<double, 2>> schedule;
    std::size_t state = 0;  ///< kState: index in y
  };

  struct Loaded {
    std::string name;
    std::shared_ptr<const DavemlModel> model;
    std::vector<Binding> bindings;
  };
  struct Ref {
    std::size_t model = 0, variable = 0;
    double si_per_unit = 1.0;
    bool none = true;
  };
  struct ModelState {
    StateBlock block;
    Ref derivative;
  };
  using Values = std::vector<std::vector<double>>;

  RhsStatus evaluate(double t, std::span<const double> y, FlightSignals& s, Values& v,
                     std::span<double> ydot) const;
  void evaluate_models(const FlightSignals& s, std::span<const double> y, Values& v) const;
  double get(const Values& v, const Ref& r) const;
  /// The variable ref names; ConfigError naming ref.path if there is none,
  /// or (need_unit) if its file unit is not in the unit table.
  Ref resolve(const DavemlVarRef& ref, bool need_unit = true) const;
  Binding bind(const Loaded& target, std::size_t input, const DavemlInputSource& src) const;
  std::vector<double> state_with_pitch(double pitch_rad) const;
  /// [rad/s] rotation of the NED frame w.r.t. the Earth at the initial position and velocity, NED axes.
  Eigen::Vector3d transport_rate_ned(const InitialConditions& ic) const;
  void trim();
  /// Declares the "states" blocks and binds their inputs.
  void add_model_states();
  /// ConfigError for a model input neither wired nor given an initialValue.
  void check_inputs_wired() const;
  /// Makes the constants that mc names under "inputs" inputs of the model.
  static void override_constants(DavemlDescription& d, const DavemlModelConfig& mc);
  /// The trim's "set": trimmed-state signals into inputs.
  void apply_trim_sets();
  /// The binding of a wired input (ConfigError naming ref.path otherwise).
  Binding& binding_of(const DavemlVarRef& ref);
  Eigen::Vector3d trim_residual(double pitch_rad) const;

  DavemlVehicleConfig config_;
  StateLayout layout_;
  RigidBodyBlocks rigid_;
  FlightEnvironment environment_;
  std::vector<Loaded> models_;
  Ref coef_force_[3], coef_moment_[3], area_, span_, chord_;
  bool has_coefficients_ = false;
  std::vector<std::array<Ref, 6>> forces_;  ///< X, Y, Z, L, M, N
  Ref mass_, inertia_[6], cm_[3];
  std::vector<ModelState> states_;
  double pitch_rad_ = 0.0;  ///< initial pitch (trimmed or from the config)
  TrimResult trim_;
  std::vector<EventSpec> events_{EventSpec{"ground_impact", EventDirection::kFalling}};
};

}  // namespace rlvsim
