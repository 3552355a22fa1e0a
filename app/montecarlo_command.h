#pragma once
// rlvsim montecarlo [CONFIG] [-n N] [-j THREADS] [-o CAMPAIGN.h5] [--dispersion FILE] [--dynamics D]
//                   [--resume] [--keep N] [--limits FILE]
// A Monte Carlo dispersion campaign (sim/campaign/campaign.h): N runs of the mission
// config with the inputs of the dispersion spec, on a pool of threads (and on
// MPI ranks under mpirun, app/campaign_mpi.h), into one HDF5 table of one row
// per run, written as the runs finish (sim/campaign/campaign_driver.h,
// sim/campaign/campaign_file.h). The spec is the "dispersion" section of FILE, else of
// CONFIG; with neither CONFIG nor FILE, the embedded default mission with
// config/wbrv/dispersion.json. A progress line on stderr shows runs done,
// failures and the time left.
//
// --resume goes on with the "not run" rows of an existing CAMPAIGN.h5 (same
// config, spec, seed and -n, checked). --keep N keeps the trajectories of the
// nominal run and of N runs (choose_kept_runs). The limits that `rlvsim report`
// checks (io/campaign_report.h) are the "limits" section of --limits FILE,
// else of the spec's file, else, for the default mission,
// config/wbrv/campaign_limits.json; they are stored in the campaign file.
//
// Exit codes: 0 campaign written (failed runs are rows with their error),
// 1 every run failed or the file could not be written, 2 bad config, spec or
// arguments, or a resume refused, 130 (143) interrupted by SIGINT (SIGTERM):
// the file then holds the finished rows and "not run" for the others.

#include <string>

#include <CLI/CLI.hpp>

namespace rlvsim::app {

struct MonteCarloOptions {
  std::string config;                  ///< empty: the embedded default mission
  std::string dispersion;              ///< campaign file with a "dispersion" section
  std::string output = "campaign.h5";  ///< campaign HDF5
  long runs = 0;                       ///< 0: the spec's /dispersion/runs
  int threads = 0;                     ///< 0: every core
  std::string dynamics;                ///< override /dynamics (six_dof, point_mass)
  bool resume = false;                 ///< go on with an interrupted CAMPAIGN.h5
  long keep = -1;                      ///< >= 0: keep the nominal and this many trajectories
  std::string limits;                  ///< file with a "limits" section
};

/// Declares the subcommand's arguments.
CLI::App* add_montecarlo_command(CLI::App& app, MonteCarloOptions& options);
/// Runs it; exit code as in the file comment.
int run_montecarlo_command(const MonteCarloOptions& options);

}  // namespace rlvsim::app
