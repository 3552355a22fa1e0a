#include "sim/daveml/daveml_vehicle_system.h"

#include <algorithm>
#include <cmath>

#include "io/config_reader.h"
#include "io/daveml_reader.h"
#include "sim/core/core_signals.h"

namespace rlvsim {

namespace {

constexpr double kSeaLevelDensity_kg_m3 = 1.225;  // US 1976, the definition of equivalent airspeed

// One signal a line, in the order of the header's list (a table, kept so).
// clang-format off
const std::vector<std::string>& signal_names() {
  static const std::vector<std::string> kNames = {
      "true_airspeed", "equivalent_airspeed", "alpha", "beta", "mach", "dynamic_pressure", "altitude",
      "latitude", "longitude", "roll", "pitch", "yaw", "p", "q", "r", "p_earth", "q_earth", "r_earth"};
  return kNames;
}

/// Signal number i of signal_names(), SI.
double signal_value(int i, const FlightSignals& s, const Eigen::Vector3d& omega_earth_eci) {
  switch (i) {
    case 0: return s.air.airspeed_m_s;
    case 1: return s.air.airspeed_m_s * std::sqrt(s.atmosphere.density_kg_m3 / kSeaLevelDensity_kg_m3);
    case 2: return s.air.alpha_rad;
    case 3: return s.air.beta_rad;
    case 4: return s.air.mach;
    case 5: return s.air.dynamic_pressure_Pa;
    case 6: return s.geodetic.altitude_m;
    case 7: return s.geodetic.latitude_rad;
    case 8: return s.geodetic.longitude_rad;
    case 9: return s.euler_ned.x();
    case 10: return s.euler_ned.y();
    case 11: return s.euler_ned.z();
    case 12: case 13: case 14: return s.omega_body[i - 12];
    default: return (s.omega_body - s.C_eci_to_body * omega_earth_eci)[i - 15];
  }
}
// clang-format on

double unit_factor_or_throw(const std::string& unit, const std::string& path, const std::string& what) {
  const auto f = daveml_unit_factor(unit);
  if (!f) throw ConfigError(path, what + " has unit \"" + unit + "\", not in the unit table; give \"unit\"");
  return *f;
}

double scheduled(const std::vector<std::array<double, 2>>& schedule, double t) {
  double value = schedule.front()[1];
  for (const auto& step : schedule) {
    if (step[0] <= t) value = step[1];
  }
  return value;
}

}  // namespace

DavemlVehicleSystem::Binding DavemlVehicleSystem::bind(const Loaded& target, std::size_t input,
                                                       const DavemlInputSource& src) const {
  Binding b;
  b.kind = src.kind;
  b.input = input;
  b.value = src.value;
  b.schedule = src.schedule;
  if (src.kind == DavemlInputSource::Kind::kSignal) {
    const auto& names = signal_names();
    const auto it = std::find(names.begin(), names.end(), src.signal);
    if (it == names.end())
      throw ConfigError(src.path + "/signal", "unknown simulation signal \"" + src.signal + "\"");
    b.signal = static_cast<int>(it - names.begin());
    const std::string& file_unit = target.model->variable(input).units;
    b.si_per_unit = src.unit ? *daveml_unit_factor(*src.unit)
                             : unit_factor_or_throw(file_unit, src.path,
                                                    target.name + "." + target.model->variable(input).var_id);
  } else if (src.kind == DavemlInputSource::Kind::kModelOutput) {
    const Ref r = resolve(DavemlVarRef{src.model, src.var, src.path});
    b.model = r.model;
    b.variable = r.variable;
  }
  return b;
}

DavemlVehicleSystem::Ref DavemlVehicleSystem::resolve(const DavemlVarRef& ref, bool need_unit) const {
  Ref r;
  if (ref.var.empty()) return r;
  const auto m =
      std::find_if(models_.begin(), models_.end(), [&](const Loaded& l) { return l.name == ref.model; });
  if (m == models_.end())
    throw ConfigError(ref.path, "no model \"" + ref.model + "\" listed before this point");
  const auto i = m->model->find(ref.var);
  if (!i) throw ConfigError(ref.path, "model \"" + ref.model + "\" has no variable \"" + ref.var + "\"");
  r.model = static_cast<std::size_t>(m - models_.begin());
  r.variable = *i;
  r.none = false;
  const auto f = daveml_unit_factor(m->model->variable(*i).units);
  r.si_per_unit = f.value_or(1.0);
  if (!f && need_unit) {
    throw ConfigError(ref.path, "unit \"" + m->model->variable(*i).units + "\" is not in the unit table");
  }
  return r;
}

DavemlVehicleSystem::DavemlVehicleSystem(const DavemlVehicleConfig& config)
    : config_(config), environment_(config.sim) {
  rigid_ = add_rigid_body_blocks(layout_, config.sim);
  for (const DavemlModelConfig& mc : config.models) {
    Loaded l;
    l.name = mc.name;
    try {
      DavemlDescription d = read_daveml_file(mc.file).description;
      override_constants(d, mc);
      l.model = std::make_shared<const DavemlModel>(d);
    } catch (const DavemlError& e) {
      throw ConfigError(mc.path + "/file", e.what());
    }
    for (const auto& [var, src] : mc.inputs) {
      const auto i = l.model->find(var);
      if (!i || !l.model->variable(*i).is_input) {
        throw ConfigError(src.path,
                          "model \"" + mc.name + "\" (" + mc.file + ") has no input \"" + var + "\"");
      }
      l.bindings.push_back(bind(l, *i, src));
    }
    for (const DavemlModel::Relation& r : l.model->relations()) {
      events_.push_back(
          EventSpec{mc.name + "." + l.model->variable(r.variable).var_id + "@" + std::to_string(r.line),
                    EventDirection::kEither});
    }
    models_.push_back(std::move(l));
  }
  if (const auto& a = config.aero_coefficients) {
    has_coefficients_ = true;
    for (int k = 0; k < 3; ++k) {
      coef_force_[k] = resolve(a->force[k]);
      coef_moment_[k] = resolve(a->moment[k]);
    }
    area_ = resolve(a->area);
    span_ = resolve(a->span);
    chord_ = resolve(a->chord);
  }
  for (const DavemlForceLoads& f : config.forces) {
    std::array<Ref, 6> refs;
    for (int k = 0; k < 3; ++k) {
      refs[k] = resolve(f.force[k]);
      refs[3 + k] = resolve(f.moment[k]);
    }
    forces_.push_back(refs);
  }
  mass_ = resolve(config.mass_properties.mass);
  for (int k = 0; k < 6; ++k) inertia_[k] = resolve(config.mass_properties.inertia[k]);
  for (int k = 0; k < 3; ++k) cm_[k] = resolve(config.mass_properties.cm_wrt_mrc[k]);
  add_model_states();
  check_inputs_wired();
  pitch_rad_ = config.sim.initial.euler_ned_rad.y();
  if (config.trim) trim();
}

void DavemlVehicleSystem::add_model_states() {
  for (const DavemlStateConfig& sc : config_.states) {
    const Ref input = resolve(sc.input);
    Loaded& l = models_[input.model];
    if (!l.model->variable(input.variable).is_input)
      throw ConfigError(sc.path + "/input", "not an input of the model");
    if (std::any_of(l.bindings.begin(), l.bindings.end(),
                    [&](const Binding& b) { return b.input == input.variable; })) {
      throw ConfigError(sc.path + "/input",
                        "already wired under /daveml_vehicle/models: a state input is the state's only");
    }
    ModelState st;
    st.block = layout_.add_block(sc.name, 1, l.model->variable(input.variable).units, sc.absolute_tolerance);
    st.derivative = resolve(sc.derivative);
    Binding b;
    b.kind = DavemlInputSource::Kind::kState;
    b.input = input.variable;
    b.state = st.block.offset;
    l.bindings.push_back(b);
    states_.push_back(st);
  }
}

void DavemlVehicleSystem::override_constants(DavemlDescription& d, const DavemlModelConfig& mc) {
  // A constant named under "inputs" becomes an input, its initialValue the default.
  for (DavemlVariable& v : d.variables) {
    if (v.is_input || v.calculation || !v.initial_value || !mc.inputs.count(v.var_id)) continue;
    const bool tabulated = std::any_of(d.functions.begin(), d.functions.end(),
                                       [&](const DavemlFunction& f) { return f.output_var_id == v.var_id; });
    if (!tabulated) v.is_input = true;
  }
}

void DavemlVehicleSystem::apply_trim_sets() {
  const std::vector<double> y = initial_state();
  FlightSignals s;
  read_rigid_body_state(rigid_, 0.0, y, s);
  environment_.evaluate(s);
  const auto& names = signal_names();
  for (const DavemlTrimConfig::Set& set : config_.trim->set) {
    const auto it = std::find(names.begin(), names.end(), set.signal);
    if (it == names.end())
      throw ConfigError(set.target.path, "unknown simulation signal \"" + set.signal + "\"");
    Binding& b = binding_of(set.target);
    const Ref r = resolve(set.target, false);
    const double per_unit =
        set.unit ? *daveml_unit_factor(*set.unit)
                 : unit_factor_or_throw(models_[r.model].model->variable(r.variable).units, set.target.path,
                                        set.target.model + "." + set.target.var);
    const double value =
        signal_value(static_cast<int>(it - names.begin()), s, environment_.omega_earth_eci()) / per_unit;
    if (b.kind == DavemlInputSource::Kind::kConstant) {
      b.value = value;
    } else if (b.kind == DavemlInputSource::Kind::kSchedule) {
      const double shift = value - scheduled(b.schedule, 0.0);
      for (auto& step : b.schedule) step[1] += shift;
    } else {
      throw ConfigError(set.target.path, "not an input wired to a \"value\" or a \"schedule\"");
    }
  }
}

void DavemlVehicleSystem::check_inputs_wired() const {
  for (std::size_t m = 0; m < models_.size(); ++m) {
    const Loaded& l = models_[m];
    const std::vector<double> defaults = l.model->initial_values();
    for (std::size_t i : l.model->inputs()) {
      const bool bound =
          std::any_of(l.bindings.begin(), l.bindings.end(), [&](const Binding& b) { return b.input == i; });
      if (!bound && std::isnan(defaults[i])) {
        throw ConfigError(
            config_.models[m].path + "/inputs",
            "input \"" + l.model->variable(i).var_id + "\" has no initialValue in the file: wire it");
      }
    }
  }
}

double DavemlVehicleSystem::get(const Values& v, const Ref& r) const {
  return r.none ? 0.0 : v[r.model][r.variable] * r.si_per_unit;
}

void DavemlVehicleSystem::evaluate_models(const FlightSignals& s, std::span<const double> y,
                                          Values& v) const {
  v.resize(models_.size());
  for (std::size_t m = 0; m < models_.size(); ++m) {
    const Loaded& l = models_[m];
    v[m] = l.model->initial_values();
    for (const Binding& b : l.bindings) {
      double& x = v[m][b.input];
      switch (b.kind) {
        case DavemlInputSource::Kind::kSignal:
          x = signal_value(b.signal, s, environment_.omega_earth_eci()) / b.si_per_unit;
          break;
        case DavemlInputSource::Kind::kModelOutput:
          x = v[b.model][b.variable];
          break;
        case DavemlInputSource::Kind::kConstant:
          x = b.value;
          break;
        case DavemlInputSource::Kind::kSchedule:
          x = scheduled(b.schedule, s.t);
          break;
        case DavemlInputSource::Kind::kState:
          x = y[b.state];
          break;
      }
    }
    l.model->evaluate(v[m]);
  }
}

RhsStatus DavemlVehicleSystem::evaluate(double t, std::span<const double> y, FlightSignals& s, Values& v,
                                        std::span<double> ydot) const {
  const Quaternion q_raw = read_rigid_body_state(rigid_, t, y, s);
  if (!environment_.evaluate(s)) return RhsStatus::kFatal;
  evaluate_models(s, y, v);

  // Loads about the MRC.
  Eigen::Vector3d F_body = Eigen::Vector3d::Zero();
  Eigen::Vector3d M_mrc_body = Eigen::Vector3d::Zero();
  if (has_coefficients_) {
    const double qS = s.air.dynamic_pressure_Pa * get(v, area_);
    const double length[3] = {get(v, span_), get(v, chord_), get(v, span_)};
    for (int k = 0; k < 3; ++k) {
      F_body[k] += qS * get(v, coef_force_[k]);
      M_mrc_body[k] += qS * length[k] * get(v, coef_moment_[k]);
    }
  }
  s.F_aero_body = F_body;
  for (const auto& refs : forces_) {
    for (int k = 0; k < 3; ++k) {
      F_body[k] += get(v, refs[k]);
      M_mrc_body[k] += get(v, refs[3 + k]);
    }
  }
  // Transfer to the CM.
  const Eigen::Vector3d r_cm_wrt_mrc_body(get(v, cm_[0]), get(v, cm_[1]), get(v, cm_[2]));
  s.M_total_cm_body = M_mrc_body - r_cm_wrt_mrc_body.cross(F_body);
  s.M_aero_cm_body = s.M_total_cm_body;
  s.F_total_body = F_body;
  s.specific_force_body = F_body / s.mass_kg;
  if (ydot.empty()) return RhsStatus::kOk;

  RigidBodyInertia inertia;
  inertia.inertia_kg_m2 = inertia_tensor(get(v, inertia_[0]), get(v, inertia_[1]), get(v, inertia_[2]),
                                         get(v, inertia_[3]), get(v, inertia_[4]), get(v, inertia_[5]));
  inertia.inverse_inertia_1_kg_m2 = inertia.inertia_kg_m2.inverse();
  rigid_.position_eci.vec<3>(ydot) = s.v_eci;
  rigid_.velocity_eci.vec<3>(ydot) = s.C_eci_to_body.transpose() * s.specific_force_body + s.a_grav_eci;
  rigid_.q_eci_to_body.vec<4>(ydot) =
      attitude_rate(q_raw, s.omega_body, config_.sim.quaternion_norm_gain_1_s);
  rigid_.omega_body.vec<3>(ydot) = angular_acceleration_body(inertia, s.omega_body, s.M_total_cm_body);
  rigid_.mass.scalar(ydot) = 0.0;
  for (const ModelState& st : states_) st.block.scalar(ydot) = v[st.derivative.model][st.derivative.variable];
  return all_finite(ydot) ? RhsStatus::kOk : RhsStatus::kFatal;
}

RhsStatus DavemlVehicleSystem::rhs(double t, std::span<const double> y, std::span<double> ydot) const {
  FlightSignals s;
  Values v;
  return evaluate(t, y, s, v, ydot);
}

void DavemlVehicleSystem::event_functions(double t, std::span<const double> y, std::span<double> g) const {
  FlightSignals s;
  Values v;
  evaluate(t, y, s, v, {});
  g[0] = s.geodetic.altitude_m - config_.sim.stop.ground_altitude_m.value_or(0.0);
  std::size_t next = 1;
  for (std::size_t m = 0; m < models_.size(); ++m) {
    const std::size_t n = models_[m].model->relations().size();
    models_[m].model->relation_margins(v[m], g.subspan(next, n));
    next += n;
  }
}

std::vector<double> DavemlVehicleSystem::discontinuity_times() const {
  std::vector<double> times;
  for (const Loaded& l : models_) {
    for (const Binding& b : l.bindings) {
      for (const auto& step : b.schedule) {
        if (step[0] > 0.0) times.push_back(step[0]);
      }
    }
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

Eigen::Vector3d DavemlVehicleSystem::transport_rate_ned(const InitialConditions& ic) const {
  // Rotation of the NED frame w.r.t. the Earth for Earth-relative velocity
  // v_ned at geodetic latitude phi and height h: (v_E / (N + h),
  // -v_N / (M + h), -v_E tan(phi) / (N + h)), with the meridian radius
  // M = a (1 - e^2) / W^3 and the prime-vertical radius N = a / W,
  // W = sqrt(1 - e^2 sin^2 phi).
  const Ellipsoid& e = environment_.ellipsoid();
  const double e2 = e.eccentricity_squared();
  const double sin_phi = std::sin(ic.latitude_rad);
  const double W = std::sqrt(1.0 - e2 * sin_phi * sin_phi);
  const double N = e.equatorial_radius_m() / W;
  const double M = e.equatorial_radius_m() * (1.0 - e2) / (W * W * W);
  const Eigen::Vector3d& v = ic.velocity_ned_m_s;
  const double h = ic.altitude_m;
  return {v.y() / (N + h), -v.x() / (M + h), -v.y() * std::tan(ic.latitude_rad) / (N + h)};
}

std::vector<double> DavemlVehicleSystem::state_with_pitch(double pitch_rad) const {
  // The initial state of the run at the trimmed pitch: ECI coincides with
  // ECEF at t = 0 (section 2.2, eq. 14); the mass is the model's.
  const InitialConditions& ic = config_.sim.initial;
  std::vector<double> y(layout_.size(), 0.0);
  std::span<double> ys(y);
  const Eigen::Vector3d r_eci = environment_.ellipsoid().ecef_from_geodetic(
      Ellipsoid::Geodetic{ic.latitude_rad, ic.longitude_rad, ic.altitude_m});
  const Eigen::Matrix3d C_eci_to_ned = Ellipsoid::C_ecef_to_ned(ic.latitude_rad, ic.longitude_rad);
  const Eigen::Vector3d& omega_earth_eci = environment_.omega_earth_eci();
  const Eigen::Matrix3d C_eci_to_body =
      dcm_from_euler321(ic.euler_ned_rad.x(), pitch_rad, ic.euler_ned_rad.z()) * C_eci_to_ned;
  Eigen::Vector3d omega_body = ic.omega_body_rad_s;
  if (config_.level_initial_rates) {
    omega_body = C_eci_to_body * (C_eci_to_ned.transpose() * transport_rate_ned(ic) + omega_earth_eci);
  } else if (ic.omega_relative_to == InitialConditions::OmegaFrame::kEcef) {
    omega_body += C_eci_to_body * omega_earth_eci;
  }
  rigid_.position_eci.vec<3>(ys) = r_eci;
  rigid_.velocity_eci.vec<3>(ys) =
      C_eci_to_ned.transpose() * ic.velocity_ned_m_s + omega_earth_eci.cross(r_eci);
  rigid_.q_eci_to_body.vec<4>(ys) = quaternion_from_dcm(C_eci_to_body);
  rigid_.omega_body.vec<3>(ys) = omega_body;
  // The mass: the mass-properties model does not depend on the flight state here.
  FlightSignals s;
  rigid_.mass.scalar(ys) = 1.0;
  for (std::size_t k = 0; k < states_.size(); ++k) states_[k].block.scalar(ys) = config_.states[k].initial;
  read_rigid_body_state(rigid_, 0.0, y, s);
  environment_.evaluate(s);
  Values v;
  evaluate_models(s, y, v);
  rigid_.mass.scalar(ys) = get(v, mass_);
  return y;
}

std::vector<double> DavemlVehicleSystem::initial_state() const { return state_with_pitch(pitch_rad_); }

Eigen::Vector3d DavemlVehicleSystem::trim_residual(double pitch_rad) const {
  // [airspeed rate m/s^2, altitude acceleration m/s^2, pitch acceleration rad/s^2].
  constexpr double kStep_s = 1e-2;  // central difference: error O(h^2 x third derivative)
  const std::vector<double> y = state_with_pitch(pitch_rad);
  std::vector<double> ydot(y.size());
  rhs(0.0, y, ydot);
  auto signals_at = [&](double h) {
    std::vector<double> yh(y);
    for (std::size_t i = 0; i < y.size(); ++i) yh[i] += h * ydot[i];
    FlightSignals s;
    read_rigid_body_state(rigid_, h, yh, s);
    environment_.evaluate(s);
    return s;
  };
  const FlightSignals plus = signals_at(kStep_s), minus = signals_at(-kStep_s);
  return {(plus.air.airspeed_m_s - minus.air.airspeed_m_s) / (2 * kStep_s),
          -(plus.v_ned.z() - minus.v_ned.z()) / (2 * kStep_s),
          rigid_.omega_body.vec<3>(std::span<const double>(ydot)).y()};
}

void DavemlVehicleSystem::trim() {
  // Newton's method with a forward-difference Jacobian on x = (control 0,
  // control 1, pitch) against (airspeed rate, altitude acceleration, pitch
  // acceleration). A control whose column vanishes sits on a DAVE-ML limit:
  // after a step, the step overshot and is halved; at the initial guess, the
  // control is held there and gives up its residual (control 0 the airspeed
  // rate, control 1 the altitude acceleration), so the others are still solved.
  Binding* controls[2] = {&binding_of(config_.trim->controls[0]), &binding_of(config_.trim->controls[1])};
  for (Binding* c : controls) {
    if (c->kind != DavemlInputSource::Kind::kConstant) {
      throw ConfigError(config_.trim->controls[c == controls[0] ? 0 : 1].path,
                        "not an input wired to a \"value\"");
    }
  }
  std::vector<std::pair<Binding*, Binding>> held;  // the binding and what it was
  for (const auto& [ref, value] : config_.trim->hold) {
    Binding& b = binding_of(ref);
    held.emplace_back(&b, b);
    b.kind = DavemlInputSource::Kind::kConstant;
    b.value = value;
  }
  auto residual = [&](const Eigen::Vector3d& x) {
    controls[0]->value = x[0];
    controls[1]->value = x[1];
    return trim_residual(x[2]);
  };
  constexpr double kPerturbation = 1e-6;  // unknowns are O(0.1) in model units and radians
  constexpr double kTolerance =
      1e-10;  // [m/s^2], [rad/s^2]: 1e-10 m/s^2 moves the altitude 1.6e-6 m in 180 s
  constexpr double kSaturated = 1e-12;  // |column|: the control moves nothing
  Eigen::Vector3d x(controls[0]->value, controls[1]->value, pitch_rad_);
  Eigen::Vector3d x_previous = x;
  Eigen::Vector3d r = residual(x);
  std::vector<int> active = {0, 1, 2};
  auto active_residual = [&] {
    double m = 0.0;
    for (int i : active) m = std::max(m, std::abs(r[i]));
    return m;
  };
  for (trim_.iterations = 0; trim_.iterations < 30 && active_residual() > kTolerance; ++trim_.iterations) {
    Eigen::Matrix3d J;
    for (int j = 0; j < 3; ++j) {
      Eigen::Vector3d xp = x;
      xp[j] += kPerturbation;
      J.col(j) = (residual(xp) - r) / kPerturbation;
    }
    const bool vanished = J.col(0).norm() < kSaturated || J.col(1).norm() < kSaturated;
    if (vanished && trim_.iterations > 0) {
      // The last step overshot into a limit: halve it.
      x = 0.5 * (x + x_previous);
      r = residual(x);
      continue;
    }
    std::erase_if(active, [&](int j) { return j < 2 && J.col(j).norm() < kSaturated; });
    const auto n = static_cast<Eigen::Index>(active.size());
    Eigen::MatrixXd Ja(n, n);
    Eigen::VectorXd ra(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      ra[i] = r[active[i]];
      for (Eigen::Index j = 0; j < n; ++j) Ja(i, j) = J(active[i], active[j]);
    }
    const Eigen::VectorXd dx = Ja.partialPivLu().solve(ra);
    x_previous = x;
    for (Eigen::Index j = 0; j < n; ++j) x[active[j]] -= dx[j];
    r = residual(x);
  }
  trim_.control[0] = x[0];
  trim_.control[1] = x[1];
  trim_.pitch_rad = pitch_rad_ = x[2];
  trim_.residual = active_residual();
  trim_.saturated = active.size() < 3;
  for (auto& [b, was] : held) *b = was;
  apply_trim_sets();
}

DavemlVehicleSystem::Binding& DavemlVehicleSystem::binding_of(const DavemlVarRef& ref) {
  const Ref r = resolve(ref, false);
  for (Binding& b : models_[r.model].bindings) {
    if (b.input == r.variable) return b;
  }
  throw ConfigError(ref.path, "\"" + ref.var + "\" is not a wired input of model \"" + ref.model + "\"");
}

double DavemlVehicleSystem::model_value(double t, std::span<const double> y, const std::string& model,
                                        const std::string& var) const {
  FlightSignals s;
  Values v;
  evaluate(t, y, s, v, {});
  const Ref r = resolve(DavemlVarRef{model, var, "model_value"});
  return v[r.model][r.variable];
}

FlightSignals DavemlVehicleSystem::flight_signals(double t, std::span<const double> y) const {
  FlightSignals s;
  Values v;
  evaluate(t, y, s, v, {});
  return s;
}

std::vector<SignalSpec> DavemlVehicleSystem::signal_specs() const { return specs_of(core_signal_defs()); }

void DavemlVehicleSystem::signal_row(double t, std::span<const double> y, std::span<double> row) const {
  FlightSignals s;
  Values v;
  evaluate(t, y, s, v, {});
  fill_row(core_signal_defs(), s, row.data());
}

}  // namespace rlvsim
