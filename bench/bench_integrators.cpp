// bench_integrators: cost and accuracy of every integrator on NESC case 9
// (eastward cannonball, 30 s) and a 1000 s two-body orbit. Not a test.
//
//   build/bench_integrators [--repeat 5] [--json FILE]
//
// For each problem and integrator setting it prints the median wall time of
// --repeat runs, steps, RHS evaluations, and the final-position error
// against a BDF run at rtol 1e-12 (the reference). Output goes to a sink that
// keeps only the last row, so the timing is the integration alone.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "io/config_reader.h"
#include "sim/config/sim_config.h"
#include "sim/generic/six_dof_system.h"
#include "solvers/integrator.h"

namespace {

class LastRowSink : public rlvsim::OutputSink {
 public:
  void on_output(double t, std::span<const double> y) override { last.assign(y.begin(), y.end()); }
  void on_event(const std::string&, double, std::span<const double>) override {}
  std::vector<double> last;
};

struct Setting {
  std::string label;
  rlvsim::IntegratorKind kind;
  double rtol;
  double step;
};

struct Outcome {
  double wall_s;
  rlvsim::SolverStats stats;
  Eigen::Vector3d r_final;
};

Outcome run_once(const rlvsim::SimConfig& base, const Setting& s, bool reference = false) {
  rlvsim::SimConfig c = base;
  if (reference) {
    // The default absolute tolerances (1e-4 m, 1e-6 m/s) would cap the
    // reference's accuracy; tighten them with the relative tolerance.
    c.absolute_tolerance["position_eci"] = 1e-8;
    c.absolute_tolerance["velocity_eci"] = 1e-11;
    c.absolute_tolerance["omega_body"] = 1e-14;
    c.absolute_tolerance["q_eci_to_body"] = 1e-14;
  }
  c.solver.kind = s.kind;
  if (s.rtol > 0) c.solver.rtol = s.rtol;
  if (s.step > 0) c.solver.fixed_step = s.step;
  c.solver.output_interval = c.stop.time_s;  // rows at t0 and t_final only
  rlvsim::SixDofSystem system(c);
  std::vector<double> y = system.initial_state();
  LastRowSink sink;
  auto integrator = rlvsim::make_integrator(c.solver);
  const auto t0 = std::chrono::steady_clock::now();
  const rlvsim::RunResult r = integrator->integrate(system, 0.0, y, c.stop.time_s, sink);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!r.success) throw std::runtime_error(s.label + ": " + r.message);
  const auto block = system.layout().block("position_eci");
  return {wall, r.stats, Eigen::Vector3d(y[block.offset], y[block.offset + 1], y[block.offset + 2])};
}

nlohmann::json orbit_config() {
  return {
      {"name", "two-body orbit, 1000 s"},
      {"earth", {{"flattening", 0.0}, {"rotation_rate_rad_s", 0.0}, {"mu_m3_s2", 3.986004418e14}}},
      {"gravity", {{"model", "point_mass"}}},
      {"vehicle", {{"mass_kg", 100.0}, {"inertia_kg_m2", {{"Ixx", 1.0}, {"Iyy", 1.0}, {"Izz", 1.0}}},
                   {"aero", {{"model", "none"}}}}},
      {"initial", {{"latitude_rad", 0.0}, {"longitude_rad", 0.0}, {"altitude_m", 500e3},
                   {"velocity_ned_m_s", {4000.0, 5000.0, 0.0}}}},
      {"stop", {{"time_s", 1000.0}}},
  };
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Integrator cost and accuracy on NESC case 9 and a two-body orbit"};
  int repeat = 5;
  std::string json_path;
  app.add_option("--repeat", repeat, "runs per setting (median reported)")->capture_default_str();
  app.add_option("--json", json_path, "also write the table as JSON");
  CLI11_PARSE(app, argc, argv);

  const std::vector<std::pair<std::string, rlvsim::SimConfig>> problems = {
      {"nesc_case_9", rlvsim::load_config_file(std::string(RLVSIM_SOURCE_DIR_BENCH) + "/validation/nesc/atmos_09.json")},
      {"two_body_1000s", rlvsim::parse_config(orbit_config(), "")},
  };
  using K = rlvsim::IntegratorKind;
  const std::vector<Setting> settings = {
      {"bdf rtol 1e-6", K::kBdf, 1e-6, 0}, {"bdf rtol 1e-8", K::kBdf, 1e-8, 0},
      {"bdf rtol 1e-10", K::kBdf, 1e-10, 0}, {"adams rtol 1e-6", K::kAdams, 1e-6, 0},
      {"adams rtol 1e-8", K::kAdams, 1e-8, 0}, {"adams rtol 1e-10", K::kAdams, 1e-10, 0},
      {"rk4 h 10 ms", K::kRk4, 0, 1e-2}, {"rk4 h 1 ms", K::kRk4, 0, 1e-3}, {"euler h 1 ms", K::kEuler, 0, 1e-3},
  };
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [name, config] : problems) {
    const Outcome reference = run_once(config, {"reference bdf rtol 1e-12", K::kBdf, 1e-12, 0}, true);
    std::printf("\n%s (reference: BDF rtol 1e-12, %ld steps)\n", name.c_str(), reference.stats.steps);
    std::printf("%-18s %12s %10s %12s %10s %16s\n", "integrator", "wall [ms]", "steps", "RHS evals", "Jac evals",
                "|dr| final [m]");
    for (const auto& s : settings) {
      std::vector<double> walls;
      Outcome o{};
      for (int i = 0; i < repeat; ++i) {
        o = run_once(config, s);
        walls.push_back(o.wall_s);
      }
      std::nth_element(walls.begin(), walls.begin() + walls.size() / 2, walls.end());
      const double median = walls[walls.size() / 2];
      const double err = (o.r_final - reference.r_final).norm();
      std::printf("%-18s %12.3f %10ld %12ld %10ld %16.3e\n", s.label.c_str(), 1e3 * median, o.stats.steps,
                  o.stats.rhs_evaluations, o.stats.jacobian_evaluations, err);
      out.push_back({{"problem", name}, {"integrator", s.label}, {"wall_s_median", median},
                     {"steps", o.stats.steps}, {"rhs_evaluations", o.stats.rhs_evaluations},
                     {"jacobian_evaluations", o.stats.jacobian_evaluations}, {"final_position_error_m", err}});
    }
  }
  if (!json_path.empty()) std::ofstream(json_path) << out.dump(2) << '\n';
  return 0;
}
