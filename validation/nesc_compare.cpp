// nesc_compare: differences of an rlvsim run against NESC check-case reference data.
//
//   nesc_compare RUN.h5 CASE_DIR [--sims 04,05]
//
// CASE_DIR is a folder such as ../shared/validation/nesc/Atmos_09_EastwardCannonball.
// For each reference tool (sim_04 and sim_05 by default: the tightest pair,
// see the README there) it prints, per signal, the largest absolute difference
// over the run (and when), and the difference at the last common time, in the
// reference's units (ft, ft/s, deg, deg/s, ...). Angles are wrap-aware.
//
// A tool's file is Atmos_NN_sim_TT.csv in CASE_DIR, or, when there is none, a
// partial excerpt Atmos_NN_sim_TT.EXCERPT_*.csv in CASE_DIR or one folder
// below (case 17: partial_excerpts_sim04_sim05/). An excerpt holds a few rows
// only; it is compared row by row, at its own times (the run must have an
// output row within 1e-6 s of each), and each row's differences are printed.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "io/hdf5_reader.h"
#include "sim/reference/nesc_comparison.h"

namespace {

/// The reference file of a tool: full file first, else an excerpt (see above).
std::filesystem::path find_reference(const std::filesystem::path& case_dir, const std::string& tool) {
  std::filesystem::path excerpt;
  for (auto it = std::filesystem::recursive_directory_iterator(case_dir);
       it != std::filesystem::recursive_directory_iterator(); ++it) {
    if (it.depth() > 0) it.disable_recursion_pending();  // CASE_DIR and one folder below
    if (!it->is_regular_file()) continue;
    const std::string name = it->path().filename().string();
    if (it.depth() == 0 && name.ends_with("_sim_" + tool + ".csv")) return it->path();
    if (name.find("_sim_" + tool + ".EXCERPT") != std::string::npos && name.ends_with(".csv")) excerpt = it->path();
  }
  return excerpt;
}

/// The first column (time) of a NESC CSV file.
std::vector<double> reference_times(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // header
  std::vector<double> times;
  while (std::getline(in, line)) {
    if (line.empty() || line == "\r") continue;
    times.push_back(std::stod(line.substr(0, line.find(','))));
  }
  return times;
}

/// Prints the differences at every row of an excerpt; false if a row has no run row.
bool compare_excerpt(const std::string& run_h5, const std::filesystem::path& file) {
  const rlvsim::NescReference ref(file.string());
  const rlvsim::TrajectoryReader run(run_h5);
  const std::vector<double> time = run.read("time");
  std::printf("\n%s vs %s (excerpt: differences at its rows)\n", run_h5.c_str(), file.filename().c_str());
  for (double t : reference_times(file)) {
    std::size_t k = 0;
    for (std::size_t i = 0; i < time.size(); ++i) {
      if (std::abs(time[i] - t) < std::abs(time[k] - t)) k = i;
    }
    if (time.empty() || std::abs(time[k] - t) > 1e-6) {
      std::fprintf(stderr, "no output row of the run at t = %.9g s (change /output/interval_s)\n", t);
      return false;
    }
    std::printf("t = %.6g s\n%-34s %18s %18s %16s\n", t, "signal", "rlvsim", "reference", "diff");
    for (const auto& m : rlvsim::nesc_signal_map()) {
      if (!ref.has(m.column)) continue;
      const double mine = run.read_rows(m.dataset, k, 1)[m.index] * m.scale;
      const double theirs = ref.at(m.column, t);
      double diff = mine - theirs;
      if (m.angle) diff = std::remainder(diff, 360.0);
      std::printf("%-34s %18.10g %18.10g %16.6g\n", m.column.c_str(), mine, theirs, diff);
    }
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Compare an rlvsim run with NESC 6-DOF check-case reference data"};
  std::string run_h5, case_dir, sims = "04,05";
  app.add_option("run", run_h5, "rlvsim HDF5 output")->required()->check(CLI::ExistingFile);
  app.add_option("case_dir", case_dir, "NESC case folder, e.g. ../shared/validation/nesc/Atmos_09_EastwardCannonball")
      ->required()
      ->check(CLI::ExistingDirectory);
  app.add_option("--sims", sims, "comma-separated reference tools")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  std::vector<std::string> tools;
  std::stringstream ss(sims);
  for (std::string s; std::getline(ss, s, ',');) tools.push_back(s);

  int compared = 0;
  for (const auto& tool : tools) {
    const std::filesystem::path file = find_reference(case_dir, tool);
    if (file.empty()) {
      std::cerr << "no sim_" << tool << " file in " << case_dir << '\n';
      continue;
    }
    try {
      if (file.filename().string().find(".EXCERPT") != std::string::npos) {
        if (!compare_excerpt(run_h5, file)) return 1;
        ++compared;
        continue;
      }
      const rlvsim::NescReference ref(file.string());
      const auto diffs = rlvsim::compare_with_nesc(run_h5, ref);
      std::printf("\n%s vs %s\n", run_h5.c_str(), file.filename().c_str());
      std::printf("%-34s %16s %10s %16s\n", "signal", "max |diff|", "at t [s]", "|diff| at end");
      for (const auto& d : diffs) {
        std::printf("%-34s %16.6g %10.2f %16.6g\n", d.column.c_str(), d.max_abs_diff, d.max_abs_diff_time,
                    d.final_abs_diff);
      }
      ++compared;
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << '\n';
      return 1;
    }
  }
  return compared > 0 ? 0 : 1;
}
