// bench_mission: accuracy per cost of every integrator on the full default
// WBRV mission (config/wbrv/mission.json, lift-off to touch down). Not a test.
//
//   build/bench_mission [--repeat 5] [--json FILE] [--quick] [--only NAME ...]
//                       [--budget-s 60] [--reference FILE] [--save-reference FILE]
//                       [--solver JSON]
//
// Settings: BDF and Adams at rtol 1e-6, 1e-8, 1e-10 (the config's max_step_s
// and other solver keys), RK4 at 10 ms and 1 ms, Euler at 1 ms, the default
// solver settings of the config ("default"), and the point-mass mode at the
// default settings. For each: median wall time of --repeat runs (a setting
// whose runs together exceed --budget-s stops early; the runs are counted),
// steps, RHS, Jacobian and root-function evaluations, error-test and Newton
// convergence failures, restarts; the touch-down point error [m] (the
// distance between the two touch-down points in ECEF) and the largest
// event-time error [s] (events matched by name and order of occurrence; the
// events one run has and the other has not are counted), both against a
// reference run: BDF at rtol 1e-12 with the models' own absolute tolerances
// (1e-9 rad on the actuators, 1e-10 on the INS quaternion and rates...), those
// of the rigid-body blocks 100 times tighter than their defaults (the point
// mass against its own reference, with the default absolute tolerances: at
// 1e-6 m on the position its touch-down guard fires at lift-off).
// --solver JSON is merged into the config's /solver section of every setting
// except the references: for tolerance studies.
//
// Timed runs integrate into a sink that keeps only the events and the last
// row, so they measure the integration. The point mass's cost against the
// 6-DOF run (the issue "point-mass reference" asks for at most a fifth): the
// process CPU time of building the system (the point mass's trim map
// included) and integrating lift-off to touch down without output, the
// smallest of the runs of "default" and "point mass default" (other processes
// on the machine only ever add to a measurement). Separately:
//   - RHS cost: at every 50 s of simulated time of a default run, the
//     right-hand side is called 2000 times at that (t, y) and mode; the mean
//     over the samples [ns per call], 6-DOF and point mass;
//   - output cost: the whole job as `rlvsim run` does it (config parse,
//     models, integration, 100 Hz HDF5 output to a temporary file, the rows
//     on the output thread; and again with the rows on the integrating
//     thread) against the same job's parse + models + integration into the
//     null sink; with every signal and with the kinematic ones
//     (/output/signals "kinematic", sim/run/signal_selection.h).
//
// --quick: one run per setting, no RK4 1 ms / Euler, which take minutes.
// --only NAME: the settings whose label contains NAME (repeatable; "rhs",
// "output" select those measurements).

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "bench/bench_shell.h"
#include "model/ellipsoid.h"
#include "sim/run/job.h"
#include "sim/config/sim_config.h"
#include "solvers/integrator.h"

namespace {

using Clock = std::chrono::steady_clock;
using rlvsim::IntegratorKind;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// [s] CPU time of this process so far.
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct EventTime {
  std::string name;
  double t;
};

/// What a timed run keeps: the events and the final state.
struct RunOutcome {
  double wall_s = 0.0;
  double cpu_s = 0.0;  ///< [s] process CPU time of building the system and integrating
  rlvsim::SolverStats stats;
  std::vector<EventTime> events;
  double t_end = 0.0;
  Eigen::Vector3d r_ecef_end = Eigen::Vector3d::Zero();  ///< [m] touch-down point
};

class EventSink : public rlvsim::OutputSink {
 public:
  void on_output(double, std::span<const double> y) override { last.assign(y.begin(), y.end()); }
  void on_event(const std::string& name, double t, std::span<const double>) override { events.push_back({name, t}); }
  std::vector<EventTime> events;
  std::vector<double> last;
};

/// Times the right-hand side at the current (t, y) and mode every sample_interval_s of simulated time.
class RhsTimingSink : public rlvsim::OutputSink {
 public:
  RhsTimingSink(const rlvsim::OdeSystem& system, double sample_interval_s, int calls)
      : system_(system), interval_(sample_interval_s), calls_(calls), ydot_(system.size()) {}
  void on_output(double t, std::span<const double> y) override {
    if (t < next_) return;
    next_ = t + interval_;
    const auto t0 = Clock::now();
    for (int i = 0; i < calls_; ++i) {
      y_.assign(y.begin(), y.end());
      system_.rhs(t, y_, ydot_);
    }
    const double copy_s = [&] {  // the state copy alone, subtracted
      const auto c0 = Clock::now();
      for (int i = 0; i < calls_; ++i) {
        y_.assign(y.begin(), y.end());
        asm volatile("" : : "r"(y_.data()) : "memory");
      }
      return seconds_since(c0);
    }();
    ns_per_call.push_back(1e9 * (std::chrono::duration<double>(Clock::now() - t0).count() - 2 * copy_s) / calls_);
  }
  void on_event(const std::string&, double, std::span<const double>) override {}
  std::vector<double> ns_per_call;

 private:
  const rlvsim::OdeSystem& system_;
  double interval_;
  int calls_;
  double next_ = 0.0;
  std::vector<double> y_, ydot_;
};

struct Setting {
  std::string label;
  bool point_mass = false;
  bool use_default_solver = false;  ///< the config's own solver section
  IntegratorKind kind = IntegratorKind::kBdf;
  double rtol = 0.0;        ///< 0 = the config's
  double fixed_step = 0.0;  ///< [s] 0 = the config's
  bool slow = false;        ///< skipped by --quick
  /// Changes to the default settings (use_default_solver): another BDF linear
  /// solver, Jacobian reuse, ...
  std::optional<rlvsim::LinearSolverKind> linear_solver;
  long jacobian_max_age_steps = -1;  ///< -1 = the config's
};

/// The default job's config with the dynamics of the setting and the solver
/// keys of solver_patch (merged into /solver), parsed.
rlvsim::SimConfig mission_config(bool point_mass, const nlohmann::json& solver_patch = nlohmann::json::object()) {
  rlvsim::JobOverrides o;
  if (point_mass) o.dynamics = "point_mass";
  nlohmann::json j = rlvsim::apply_overrides(rlvsim::default_job_config(), o);
  j["solver"].merge_patch(solver_patch);
  return rlvsim::parse_config(j, rlvsim::default_job_data_directory());
}

rlvsim::SimConfig configure(const rlvsim::SimConfig& base, const Setting& s, bool reference) {
  rlvsim::SimConfig c = base;
  if (s.linear_solver) c.solver.linear_solver = *s.linear_solver;
  if (s.jacobian_max_age_steps >= 0) c.solver.jacobian_max_age_steps = s.jacobian_max_age_steps;
  if (!s.use_default_solver) {
    c.solver.kind = s.kind;
    if (s.rtol > 0) c.solver.rtol = s.rtol;
    if (s.fixed_step > 0) c.solver.fixed_step = s.fixed_step;
  }
  if (reference) {
    // The models' own absolute tolerances (not the config's), and on the
    // rigid-body blocks 100 times tighter than their defaults
    // (sim/core/rigid_body_blocks.h), so that they do not cap the reference's accuracy.
    c.absolute_tolerance.clear();
    c.absolute_tolerance["position_eci"] = 1e-6;
    c.absolute_tolerance["velocity_eci"] = 1e-8;
    c.absolute_tolerance["q_eci_to_body"] = 1e-12;
    c.absolute_tolerance["omega_body"] = 1e-12;
    c.absolute_tolerance["mass"] = 1e-8;
  }
  return c;
}

RunOutcome run_once(const rlvsim::SimConfig& c) {
  const double cpu0 = cpu_seconds();
  auto system = rlvsim::make_system(c);
  std::vector<double> y = system->initial_state();
  EventSink sink;
  auto integrator = rlvsim::make_integrator(c.solver);
  const auto t0 = Clock::now();
  const rlvsim::RunResult r = integrator->integrate(*system, 0.0, y, c.stop.time_s, sink);
  RunOutcome o;
  o.wall_s = seconds_since(t0);
  o.cpu_s = cpu_seconds() - cpu0;
  if (!r.success) throw std::runtime_error(r.message);
  o.stats = r.stats;
  o.events = std::move(sink.events);
  o.t_end = r.t_end;
  const auto b = system->layout().block("position_eci");
  const Eigen::Vector3d r_eci(y[b.offset], y[b.offset + 1], y[b.offset + 2]);
  // ECI = ECEF at t = 0 (sim/mission/mission_system.cpp initial_state).
  o.r_ecef_end = rlvsim::Ellipsoid::C_eci_to_ecef(c.earth.rotation_rate_rad_s * r.t_end) * r_eci;
  return o;
}

struct EventComparison {
  std::vector<std::pair<std::string, double>> errors;  ///< every matched event: name#k, t - t_ref [s]
  double max_error_s = 0.0;
  std::string worst;     ///< name of the event with the largest error
  int unmatched = 0;     ///< occurrences only one of the runs has
};

EventComparison compare_events(const std::vector<EventTime>& run, const std::vector<EventTime>& ref) {
  std::map<std::string, std::vector<double>> a, b;
  for (const auto& e : run) a[e.name].push_back(e.t);
  for (const auto& e : ref) b[e.name].push_back(e.t);
  EventComparison c;
  for (const auto& [name, times] : a) {
    const auto it = b.find(name);
    const std::size_t n_ref = it == b.end() ? 0 : it->second.size();
    const std::size_t n = std::min(times.size(), n_ref);
    for (std::size_t k = 0; k < n; ++k) {
      c.errors.push_back({name + "#" + std::to_string(k + 1), times[k] - it->second[k]});
      const double e = std::abs(times[k] - it->second[k]);
      if (e > c.max_error_s) {
        c.max_error_s = e;
        c.worst = name + (k > 0 ? "#" + std::to_string(k + 1) : "");
      }
    }
    c.unmatched += static_cast<int>(std::max(times.size(), n_ref) - n);
  }
  for (const auto& [name, times] : b) {
    if (!a.count(name)) c.unmatched += static_cast<int>(times.size());
  }
  return c;
}

nlohmann::json to_json(const RunOutcome& o) {
  nlohmann::json ev = nlohmann::json::array();
  for (const auto& e : o.events) ev.push_back({{"name", e.name}, {"time_s", e.t}});
  return {{"t_end_s", o.t_end},
          {"r_ecef_end_m", {o.r_ecef_end.x(), o.r_ecef_end.y(), o.r_ecef_end.z()}},
          {"steps", o.stats.steps},
          {"events", ev}};
}

RunOutcome from_json(const nlohmann::json& j) {
  RunOutcome o;
  o.t_end = j.at("t_end_s");
  const auto& r = j.at("r_ecef_end_m");
  o.r_ecef_end = Eigen::Vector3d(r[0], r[1], r[2]);
  o.stats.steps = j.at("steps");
  for (const auto& e : j.at("events")) o.events.push_back({e.at("name"), e.at("time_s")});
  return o;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

bool selected(const std::vector<std::string>& only, const std::string& label) {
  if (only.empty()) return true;
  return std::any_of(only.begin(), only.end(), [&](const std::string& o) { return label.find(o) != std::string::npos; });
}

/// Mean RHS cost over samples of a default run [ns per call].
double rhs_cost_ns(const rlvsim::SimConfig& c, std::vector<double>* samples) {
  auto system = rlvsim::make_system(c);
  std::vector<double> y = system->initial_state();
  RhsTimingSink sink(*system, 50.0, 2000);
  auto integrator = rlvsim::make_integrator(c.solver);
  const rlvsim::RunResult r = integrator->integrate(*system, 0.0, y, c.stop.time_s, sink);
  if (!r.success) throw std::runtime_error(r.message);
  *samples = sink.ns_per_call;
  double sum = 0.0;
  for (double v : sink.ns_per_call) sum += v;
  return sink.ns_per_call.empty() ? 0.0 : sum / static_cast<double>(sink.ns_per_call.size());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Accuracy per cost of the integrators on the full WBRV mission"};
  int repeat = 5;
  double budget_s = 60.0;
  bool quick = false, list_events = false;
  std::vector<std::string> only;
  std::string json_path, reference_path, save_reference_path, solver_patch_text = "{}";
  app.add_option("--repeat", repeat, "runs per setting (median reported)")->capture_default_str();
  app.add_option("--budget-s", budget_s, "stop repeating a setting once its runs took this long [s]")
      ->capture_default_str();
  app.add_flag("--quick", quick, "one run per setting, no RK4 1 ms or Euler");
  app.add_flag("--events", list_events, "list every event's time error");
  app.add_option("--only", only, "only the settings whose label contains this text (repeatable)");
  app.add_option("--json", json_path, "also write the results as JSON");
  app.add_option("--reference", reference_path,
                 "read the reference runs from this file (written by --save-reference with the same build)");
  app.add_option("--save-reference", save_reference_path, "write the reference runs to this file");
  app.add_option("--solver", solver_patch_text,
                 "JSON merged into the config's /solver for every setting but the references, e.g. "
                 "'{\"absolute_tolerance\": {\"actuator_*\": 1e-6}}'");
  CLI11_PARSE(app, argc, argv);
  if (quick) repeat = 1;
  const nlohmann::json solver_patch = nlohmann::json::parse(solver_patch_text);

  const rlvsim::SimConfig six_dof = mission_config(false, solver_patch);
  const rlvsim::SimConfig point_mass = mission_config(true, solver_patch);
  const rlvsim::IntegratorSettings& d = six_dof.solver;
  std::printf("mission: %s\ndefault solver: %s rtol %g max_step %g s, output every %g s\n", six_dof.name.c_str(),
              rlvsim::to_string(d.kind).c_str(), d.rtol, d.max_step, d.output_interval);

  using K = IntegratorKind;
  const std::vector<Setting> settings = {
      {"default", false, true},
      {"default sundials_dense", false, true, K::kBdf, 0, 0, false, rlvsim::LinearSolverKind::kSundialsDense},
      {"default eigen_lu", false, true, K::kBdf, 0, 0, false, rlvsim::LinearSolverKind::kEigenLu},
      {"default jac age 51", false, true, K::kBdf, 0, 0, false, std::nullopt, 51},
      {"default jac age 500", false, true, K::kBdf, 0, 0, false, std::nullopt, 500},
      {"bdf rtol 1e-6", false, false, K::kBdf, 1e-6},
      {"bdf rtol 1e-8", false, false, K::kBdf, 1e-8},
      {"bdf rtol 1e-10", false, false, K::kBdf, 1e-10},
      {"adams rtol 1e-6", false, false, K::kAdams, 1e-6},
      {"adams rtol 1e-8", false, false, K::kAdams, 1e-8},
      {"adams rtol 1e-10", false, false, K::kAdams, 1e-10},
      {"rk4 h 10 ms", false, false, K::kRk4, 0, 1e-2},
      {"rk4 h 1 ms", false, false, K::kRk4, 0, 1e-3, true},
      {"euler h 1 ms", false, false, K::kEuler, 0, 1e-3, true},
      {"point mass default", true, true},
  };
  const Setting reference_setting{"reference bdf rtol 1e-12", false, false, K::kBdf, 1e-12};

  // References (6-DOF and point mass), computed or read.
  std::map<std::string, RunOutcome> reference;
  if (!reference_path.empty()) {
    std::ifstream in(reference_path);
    const nlohmann::json j = nlohmann::json::parse(in);
    reference["six_dof"] = from_json(j.at("six_dof"));
    reference["point_mass"] = from_json(j.at("point_mass"));
    std::printf("references read from %s\n", reference_path.c_str());
  } else {
    for (const auto& [key, base] : {std::pair{"six_dof", &six_dof}, std::pair{"point_mass", &point_mass}}) {
      const RunOutcome r = run_once(configure(*base, reference_setting, true));
      std::printf("reference %-10s BDF rtol 1e-12: %ld steps, %.1f s wall, touch down at %.4f s\n", key,
                  r.stats.steps, r.wall_s, r.t_end);
      reference[key] = r;
    }
  }
  if (!save_reference_path.empty()) {
    std::ofstream(save_reference_path) << nlohmann::json{{"six_dof", to_json(reference["six_dof"])},
                                                         {"point_mass", to_json(reference["point_mass"])}}
                                              .dump(1)
                                       << '\n';
  }

  nlohmann::json out;
  out["mission"] = six_dof.name;
  out["default_solver"] = {{"integrator", rlvsim::to_string(d.kind)}, {"rtol", d.rtol}, {"max_step_s", d.max_step}};
  out["settings"] = nlohmann::json::array();
  std::printf("\n%-20s %9s %5s %8s %9s %7s %6s %8s %6s %6s %6s %11s %11s %s\n", "setting", "wall [s]", "runs", "steps",
              "RHS", "Jac", "LU", "roots", "errf", "nlcf", "rest", "|dr_td| [m]", "max dt_ev[s]", "(worst event, unmatched)");
  std::map<std::string, double> least_cpu_s;  ///< per setting, the smallest CPU time of its runs
  for (const Setting& s : settings) {
    if (!selected(only, s.label) || (quick && s.slow)) continue;
    const rlvsim::SimConfig c = configure(s.point_mass ? point_mass : six_dof, s, false);
    const RunOutcome& ref = reference[s.point_mass ? "point_mass" : "six_dof"];
    std::vector<double> walls, cpus;
    RunOutcome o;
    double spent = 0.0;
    try {
      for (int i = 0; i < repeat && (i == 0 || spent < budget_s); ++i) {
        o = run_once(c);
        walls.push_back(o.wall_s);
        cpus.push_back(o.cpu_s);
        spent += o.wall_s;
      }
    } catch (const std::exception& e) {
      std::printf("%-20s failed: %s\n", s.label.c_str(), e.what());
      out["settings"].push_back({{"setting", s.label}, {"failed", e.what()}});
      continue;
    }
    const double wall = median(walls);
    least_cpu_s[s.label] = *std::min_element(cpus.begin(), cpus.end());
    const double dr = (o.r_ecef_end - ref.r_ecef_end).norm();
    const EventComparison ev = compare_events(o.events, ref.events);
    const auto& st = o.stats;
    std::printf("%-20s %9.3f %5zu %8ld %9ld %7ld %6ld %8ld %6ld %6ld %6ld %11.3e %11.3e (%s, %d)\n", s.label.c_str(), wall,
                walls.size(), st.steps, st.rhs_evaluations, st.jacobian_evaluations, st.linear_setups, st.root_evaluations,
                st.error_test_failures, st.nonlinear_convergence_failures, st.restarts, dr, ev.max_error_s,
                ev.worst.c_str(), ev.unmatched);
    if (list_events) {
      for (const auto& [name, e] : ev.errors) std::printf("    %-50s %+.3e s\n", name.c_str(), e);
    }
    std::fflush(stdout);
    out["settings"].push_back({{"setting", s.label},
                               {"integrator", rlvsim::to_string(c.solver.kind)},
                               {"rtol", c.solver.rtol},
                               {"fixed_step_s", c.solver.fixed_step},
                               {"max_step_s", c.solver.max_step},
                               {"dynamics", s.point_mass ? "point_mass" : "six_dof"},
                               {"wall_s_median", wall},
                               {"runs", walls.size()},
                               {"steps", st.steps},
                               {"rhs_evaluations", st.rhs_evaluations},
                               {"jacobian_evaluations", st.jacobian_evaluations},
                               {"linear_setups", st.linear_setups},
                               {"root_evaluations", st.root_evaluations},
                               {"error_test_failures", st.error_test_failures},
                               {"nonlinear_iterations", st.nonlinear_iterations},
                               {"nonlinear_convergence_failures", st.nonlinear_convergence_failures},
                               {"restarts", st.restarts},
                               {"events", o.events.size()},
                               {"touchdown_time_s", o.t_end},
                               {"touchdown_point_error_m", dr},
                               {"max_event_time_error_s", ev.max_error_s},
                               {"worst_event", ev.worst},
                               {"unmatched_events", ev.unmatched}});
  }

  if (least_cpu_s.count("default") && least_cpu_s.count("point mass default")) {
    const double six = least_cpu_s["default"], pm = least_cpu_s["point mass default"];
    std::printf("\npoint mass / 6-DOF cost (CPU time of building the system and integrating, no output, smallest of "
                "the runs): %.3f s / %.3f s = %.3f (the issue asks at most 0.2)\n",
                pm, six, pm / six);
    out["cpu_s"] = {{"six_dof", six}, {"point_mass", pm}, {"ratio", pm / six}};
  }

  if (selected(only, "rhs")) {
    std::vector<double> s6, sp;
    const double ns6 = rhs_cost_ns(six_dof, &s6);
    const double nsp = rhs_cost_ns(point_mass, &sp);
    const auto [mn6, mx6] = std::minmax_element(s6.begin(), s6.end());
    const auto [mnp, mxp] = std::minmax_element(sp.begin(), sp.end());
    std::printf("\nRHS cost (mean over %zu / %zu samples, every 50 s of flight): 6-DOF %.0f ns (%.0f-%.0f), "
                "point mass %.0f ns (%.0f-%.0f)\n",
                s6.size(), sp.size(), ns6, *mn6, *mx6, nsp, *mnp, *mxp);
    out["rhs_ns"] = {{"six_dof", ns6}, {"point_mass", nsp}, {"six_dof_samples", s6}, {"point_mass_samples", sp}};
  }

  if (selected(only, "output")) {
    // The whole job as `rlvsim run` does it, at 100 Hz output, against parse +
    // models + integration into the null sink: every signal, and the
    // kinematic ones (/output/signals, sim/run/signal_selection.h), each with the
    // rows on the output thread and on the integrating thread.
    const std::string h5 = (std::filesystem::temp_directory_path() / "bench_mission_output.h5").string();
    const std::vector<std::string> selections = {"all", "kinematic"};
    std::map<std::string, std::vector<double>> walls;  // "<selection>/<threads>"
    std::vector<double> null_walls;
    for (int i = 0; i < std::max(repeat, 1); ++i) {
      for (const std::string& selection : selections) {
        for (bool output_thread : {true, false}) {
          rlvsim::JobOptions opt;
          opt.output_path = h5;
          opt.overrides.output_rate_hz = 100.0;
          opt.overrides.output_signals = selection;
          opt.output_thread = output_thread;
          std::ostringstream log;
          const auto t0 = Clock::now();
          nlohmann::json job_config = rlvsim::default_job_config();
          job_config["solver"].merge_patch(solver_patch);
          const rlvsim::JobResult r = rlvsim::run_job(job_config, rlvsim::default_job_data_directory(), opt, log);
          walls[selection + (output_thread ? "/thread" : "/inline")].push_back(seconds_since(t0));
          if (r.exit_code != 0) throw std::runtime_error("job failed: " + log.str());
        }
      }
      const auto t1 = Clock::now();
      const rlvsim::SimConfig c = mission_config(false, solver_patch);
      run_once(c);
      null_walls.push_back(seconds_since(t1));
    }
    std::filesystem::remove(h5);
    const double null = median(null_walls);
    std::printf("\nwhole job, default settings, without output (parse + models + integration): %.3f s\n", null);
    for (const std::string& selection : selections) {
      const double job = median(walls[selection + "/thread"]), one = median(walls[selection + "/inline"]);
      std::printf("  100 Hz HDF5 output of %-9s signals: %.3f s, output adds %.3f s = %.1f %% (rows on the output "
                  "thread); %.3f s, adds %.1f %% (rows on the integrating thread)\n",
                  selection.c_str(), job, job - null, 100.0 * (job - null) / null, one, 100.0 * (one - null) / null);
      out["output"][selection] = {{"job_100hz_wall_s", job}, {"job_without_output_wall_s", null},
                                  {"added_fraction", (job - null) / null}, {"job_100hz_one_thread_wall_s", one},
                                  {"added_fraction_one_thread", (one - null) / null}};
    }
  }
  if (selected(only, "output")) {
    // The same as a user runs it: fresh `rlvsim run` processes of the default
    // job, whose start-up (libraries, config parse, tables, a cold heap) the
    // in-process repeats above find done. The settings alternate, so that a
    // slow spell of the machine does not fall on one of them alone.
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe").parent_path() / "rlvsim";
    if (!solver_patch.empty()) {
      std::printf("\n(--solver given: the process timings, which run the default job as it is, are skipped)\n");
    } else if (!std::filesystem::exists(exe)) {
      std::printf("\n(no %s beside this program: the process timings are skipped)\n", exe.c_str());
    } else {
      const std::string h5 = (std::filesystem::temp_directory_path() / "bench_mission_process.h5").string();
      const std::vector<std::pair<std::string, std::string>> settings = {
          {"events only", "--output-rate 0.001"},
          {"100 Hz, every signal", "--output-rate 100"},
          {"100 Hz, kinematic signals", "--output-rate 100 --output-signals kinematic"}};
      std::map<std::string, std::vector<double>> walls;
      for (int i = 0; i < std::max(repeat, 1); ++i) {
        for (const auto& setting : settings) {
          const rlvsim::bench::Shell r =
              rlvsim::bench::shell("'" + exe.string() + "' run -o '" + h5 + "' " + setting.second + " > /dev/null");
          if (r.exit_code != 0) throw std::runtime_error("rlvsim run " + setting.second + " failed: " + r.output);
          walls[setting.first].push_back(r.wall_s);
        }
      }
      std::filesystem::remove(h5);
      const double base = median(walls[settings[0].first]);
      std::printf("\nwhole job as a process (`rlvsim run`, default job, median of %d):\n", std::max(repeat, 1));
      for (const auto& setting : settings) {
        const double w = median(walls[setting.first]);
        std::printf("  %-26s %.3f s", setting.first.c_str(), w);
        if (&setting != &settings[0]) std::printf(", output adds %.3f s = %.1f %%", w - base, 100.0 * (w - base) / base);
        std::printf("\n");
        out["process"][setting.first] = {{"wall_s", w}, {"samples", walls[setting.first]}};
      }
    }
  }
  if (!json_path.empty()) std::ofstream(json_path) << out.dump(2) << '\n';
  return 0;
}
