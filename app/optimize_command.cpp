#include "app/optimize_command.h"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "app/output_paths.h"
#include "io/config_reader.h"
#include "sim/reference/ascent_optimizer.h"
#include "rlvsim/default_config.h"
#include "sim/run/job.h"
#include "sim/config/sim_config.h"

namespace rlvsim::app {

CLI::App* add_optimize_command(CLI::App& app, OptimizeOptions& o) {
  auto* sub = app.add_subcommand("optimize",
                                 "ascent steering for maximum burn-out Mach (point mass, NLopt COBYLA) and the "
                                 "point-mass reference trajectory");
  sub->add_option("config", o.config, "mission config (default: the embedded default mission)");
  sub->add_option("-o,--output", o.output, "ascent_guidance JSON to write (the CSV table beside it)")
      ->capture_default_str();
  sub->add_option("--reference", o.reference, "point-mass reference trajectory HDF5 (default: OUTPUT stem .reference.h5)");
  sub->add_option("--max-evaluations", o.max_evaluations, "override /optimize/max_evaluations")
      ->check(CLI::PositiveNumber);
  return sub;
}

namespace {
std::string describe(const AscentPerformance& p) {
  if (!p.success) return "failed: " + p.message;
  return fmt::format("burn-out Mach {:.4f} at {:.2f} s ({:.2f} km); max q {:.1f} kPa; max |q alpha| {:.0f} Pa rad "
                     "at {:.1f} s; separation {:.2f} s; apogee {:.2f} km",
                     p.burnout_mach, p.burnout_time_s, p.burnout_altitude_m / 1e3, p.max_dynamic_pressure_Pa / 1e3,
                     p.max_q_alpha_Pa_rad, p.max_q_alpha_time_s, p.separation_time_s, p.apogee_m / 1e3);
}

/// -o empty, or naming the config or a file it names (app/output_paths.h): true if refused.
bool refuse_optimize_output(const OptimizeOptions& o) {
  if (refuse_empty_output("optimize", "-o/--output", o.output)) return true;
  const auto inputs = o.config.empty() ? config_json_inputs(default_job_config(), default_job_data_directory())
                                       : config_inputs(o.config);
  return refuse_output_over_input("optimize", o.output, inputs) ||
         refuse_output_over_input("optimize", o.reference, inputs);
}
}  // namespace

int run_optimize_command(const OptimizeOptions& o) {
  if (refuse_optimize_output(o)) return 2;
  nlohmann::json j;
  std::string base, source;
  try {
    if (o.config.empty()) {
      j = default_job_config();
      base = default_job_data_directory();
      source = kDefaultConfigName;
    } else {
      j = read_json_file(o.config);
      base = std::filesystem::absolute(std::filesystem::path(o.config)).parent_path().string();
      source = o.config;
    }
    if (o.max_evaluations > 0) {
      // /optimize may name a file beside the config: inline it to override one key.
      if (j.contains("optimize") && j["optimize"].is_string()) {
        std::filesystem::path file(j["optimize"].get<std::string>());
        if (file.is_relative()) file = std::filesystem::path(base) / file;
        j["optimize"] = read_json_file(file.string());
      }
      j["optimize"]["max_evaluations"] = o.max_evaluations;
    }
  } catch (const std::exception& e) {
    std::cerr << e.what() << '\n';
    return 2;
  }
  std::unique_ptr<AscentOptimizer> optimizer;
  try {
    optimizer = std::make_unique<AscentOptimizer>(parse_config(j, base));
  } catch (const ConfigError& e) {
    std::cerr << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "config error: " << e.what() << '\n';
    return 2;
  }
  const AscentOptimizationSettings& s = optimizer->settings();
  std::cout << fmt::format("optimising the ascent steering of {}: {} pitch knots, max burn-out Mach subject to "
                           "q <= {:.0f} Pa, |q alpha| <= {:.0f} Pa rad, apogee {:.1f}-{:.1f} km (NLopt COBYLA, "
                           "at most {} flights)\n",
                           source, s.knot_times_s.size(), s.max_dynamic_pressure_Pa, s.max_q_alpha_Pa_rad,
                           s.min_apogee_m / 1e3, s.max_apogee_m / 1e3, s.max_evaluations);
  const AscentOptimizationResult r = optimizer->optimize([](int k, const AscentPerformance& p) {
    std::fprintf(stderr, "\r  flight %4d: Mach %.4f, |q alpha| %6.0f Pa rad, apogee %6.2f km   ", k, p.burnout_mach,
                 p.max_q_alpha_Pa_rad, p.apogee_m / 1e3);
    std::fflush(stderr);
  });
  std::fprintf(stderr, "\n");
  std::cout << "starting guess: " << describe(r.initial) << '\n'
            << "optimum:        " << describe(r.optimum) << '\n'
            << fmt::format("{} flights, NLopt: {}; constraints {}\n", r.evaluations, r.nlopt_result,
                           r.feasible ? "met" : "NOT met");
  std::string csv;
  try {
    csv = write_steering_files(o.output, r, s, source);
  } catch (const std::exception& e) {
    std::cerr << "output error: " << e.what() << '\n';
    return 1;
  }
  std::cout << "wrote " << o.output << " and " << csv << '\n';

  // The point-mass reference trajectory of the whole mission with this steering.
  JobOptions jo;
  std::filesystem::path ref = o.reference;
  if (o.reference.empty()) {
    ref = std::filesystem::path(o.output);
    ref.replace_extension(".reference.h5");
  }
  jo.output_path = ref.string();
  jo.overrides.dynamics = "point_mass";
  jo.overrides.ascent_steering_file = o.output;
  const JobResult jr = run_job(j, base, jo, std::cerr);
  std::cout << jr.summary;
  if (jr.exit_code != 0) return jr.exit_code;
  return r.feasible ? 0 : 1;
}

}  // namespace rlvsim::app
