#include "app/montecarlo_command.h"

#include <sched.h>
#include <unistd.h>

#include <cstdio>
#include <functional>
#include <fstream>
#include <iostream>
#include <memory>
#include <thread>

#include <fmt/format.h>

#include "app/campaign_mpi.h"
#include "app/interrupt.h"
#include "app/output_paths.h"
#include "io/config_reader.h"
#include "sim/campaign/campaign.h"
#include "sim/campaign/campaign_driver.h"
#include "sim/campaign/campaign_request.h"
#include "sim/run/job.h"
#include "rlvsim/default_config.h"

namespace rlvsim::app {

namespace {

/// The cores this process may run on (its affinity mask): mpirun binds each
/// rank, e.g. OpenMPI to one core when it starts 2 ranks or fewer.
int usable_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) != 0) return static_cast<int>(std::thread::hardware_concurrency());
  return CPU_COUNT(&set);
}

std::string format_duration(double s) {
  if (!(s >= 0.0)) return "?";
  if (s < 120.0) return fmt::format("{:.0f} s", s);
  if (s < 7200.0) return fmt::format("{:.1f} min", s / 60.0);
  return fmt::format("{:.1f} h", s / 3600.0);
}

}  // namespace

CLI::App* add_montecarlo_command(CLI::App& app, MonteCarloOptions& o) {
  auto* sub = app.add_subcommand("montecarlo",
                                 "Monte Carlo dispersion campaign: N runs on every core into one HDF5 table");
  sub->add_option("config", o.config, "mission config (default: the embedded default mission)");
  sub->add_option("-n,--runs", o.runs, "number of runs (default: /dispersion/runs)")->check(CLI::PositiveNumber);
  sub->add_option("-j,--threads", o.threads, "worker threads (default: every core)")->check(CLI::PositiveNumber);
  sub->add_option("-o,--output", o.output, "campaign HDF5 file")->capture_default_str();
  sub->add_option("--dispersion", o.dispersion,
                  "campaign file with a \"dispersion\" section (default: CONFIG's own, or config/wbrv/dispersion.json "
                  "for the default mission)");
  sub->add_option("--dynamics", o.dynamics, "override /dynamics: six_dof or point_mass")
      ->check(CLI::IsMember({"six_dof", "point_mass"}));
  sub->add_flag("--resume", o.resume,
                "go on with the 'not run' rows of an existing CAMPAIGN.h5 (its config, spec, seed and -n must match)");
  sub->add_option("--keep", o.keep,
                  "keep the full trajectories of the nominal run and of N runs (the edge of the landing footprint) "
                  "under /trajectories")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--limits", o.limits,
                  "file with a \"limits\" section checked by `rlvsim report` (default: the spec file's, or "
                  "config/wbrv/campaign_limits.json for the default mission)");
  return sub;
}

namespace {

/// The campaign asked for, and what to tell the user about it; exit code 0, 1 or 2 as in the file comment.
struct Setup {
  ResolvedCampaign resolved;
  int code = 0;
  std::string error;
};

/// Every rank resolves the campaign itself; rank 0 also checks that the file can be created.
Setup resolve_setup(const MonteCarloOptions& o, bool root, MpiCampaignTransport* mpi) {
  Setup s;
  try {
    s.resolved = resolve_campaign({o.config, o.dispersion, o.limits, o.dynamics});
  } catch (const ConfigError& e) {
    s.error = e.what();
    s.code = 2;
  } catch (const std::exception& e) {
    s.error = std::string("config error: ") + e.what();
    s.code = 2;
  }
  if (s.code == 0 && root && !o.resume) {
    // Fail before the campaign spends its time if the file cannot be created.
    std::ofstream probe(o.output, std::ios::app);
    if (!probe) {
      s.error = "output error: cannot create '" + o.output + "'";
      s.code = 1;
    }
  }
  if (mpi != nullptr && !mpi->all_agree(s.code == 0) && s.code == 0) {
    s.code = 2;  // another rank could not read the config: it said why
  }
  return s;
}

/// The progress line on stderr: rewritten in place on a terminal, a line every tenth of the campaign in a log.
std::function<void(const CampaignProgress&)> progress_printer(bool terminal) {
  auto next_report = std::make_shared<std::size_t>(0);
  return [terminal, next_report](const CampaignProgress& p) {
    const double left = p.done > 0 ? p.elapsed_s / static_cast<double>(p.done) * static_cast<double>(p.total - p.done)
                                   : -1.0;
    const std::string line = fmt::format("  runs {}/{}, {} failed, {:.2f} runs/s, {} left", p.done, p.total, p.failed,
                                         p.done / std::max(p.elapsed_s, 1e-9), format_duration(left));
    if (terminal) {
      std::fprintf(stderr, "\r%-72s", line.c_str());
      std::fflush(stderr);
    } else if (p.done >= *next_report || p.done == p.total) {
      std::fprintf(stderr, "%s\n", line.c_str());
      *next_report = p.done + std::max<std::size_t>(1, p.total / 10);
    }
  };
}

CampaignJob make_job(const MonteCarloOptions& o, const nlohmann::json& limits, const MpiCampaignTransport* mpi) {
  CampaignJob job;
  job.output = o.output;
  job.resume = o.resume;
  if (o.keep >= 0) job.keep = static_cast<std::size_t>(o.keep);
  job.limits = limits;
  job.runs = o.runs;
  job.threads = o.threads;
  if (job.threads <= 0 && mpi != nullptr) {
    // The ranks on one node share its cores, and a rank bound to fewer (mpirun's default binding) gets those:
    // more threads than its cores would only take turns on them.
    const int share = static_cast<int>(std::thread::hardware_concurrency()) / std::max(1, mpi->local_size());
    job.threads = std::max(1, std::min(share, usable_cores()));
  }
  return job;
}

void print_plan(const MonteCarloOptions& o, const ResolvedCampaign& r, const MpiCampaignTransport* mpi) {
  const Campaign& campaign = r.campaign;
  const std::size_t total = static_cast<std::size_t>(o.runs > 0 ? o.runs : campaign.spec.runs);
  std::cout << fmt::format("campaign: {} runs of {} ({} dispersed parameters from {}, base seed {}){}{}\n", total,
                           o.config.empty() ? std::string(kDefaultConfigName) : o.config,
                           campaign.spec.parameters.size(), r.spec_source, campaign.spec.base_seed,
                           mpi ? fmt::format(", {} MPI ranks", mpi->size()) : std::string(),
                           o.resume ? ", resuming " + o.output : std::string());
  if (!r.limits_source.empty()) std::cout << "limits: " << r.limits_source << '\n';
  std::cout.flush();
}

/// Rank 0 after the job: failures, warnings, the counts, who did what, and where the file is.
void print_result(const MonteCarloOptions& o, const CampaignJobResult& r) {
  std::size_t shown = 0;
  for (const CampaignRow& row : r.rows) {
    if (row.status == CampaignRunStatus::kFailed && shown < 5) {
      std::cerr << "run " << row.index << " failed: " << row.error << '\n';
      ++shown;
    }
  }
  for (const std::string& w : r.warnings) std::cerr << "warning: " << w << '\n';
  if (!r.error.empty()) std::cerr << r.error << '\n';
  std::cout << fmt::format(
      "{} runs done now ({} complete, {} failed, {} not run in the file){} with {} rank(s) x {} thread(s) in {:.1f} s "
      "({:.2f} runs/s)\n",
      r.done_now, r.complete, r.failed, r.not_run, r.interrupted ? ", campaign interrupted" : "", r.ranks, r.threads,
      r.wall_time_s, static_cast<double>(r.done_now) / std::max(r.wall_time_s, 1e-9));
  if (r.ranks > 1) {
    // Who did what: with runs dealt on demand the ranks' last rows come close together.
    for (std::size_t k = 0; k < r.shares.size(); ++k) {
      const CampaignRankShare& s = r.shares[k];
      std::cout << fmt::format("  rank {}: {} runs, {:.1f} s of runs, last row at {:.1f} s of {:.1f} s\n", k, s.runs,
                               s.busy_s, s.last_row_s, r.runs_wall_time_s);
    }
  }
  if (!r.kept.empty()) {
    std::string list;
    for (const auto& k : r.kept) list += (list.empty() ? "" : ", ") + k;
    std::cout << "kept trajectories: " << list << '\n';
  }
  std::cout << "output: " << o.output << (r.interrupted ? " (resume with --resume)" : "") << '\n';
}

}  // namespace

int run_montecarlo_command(const MonteCarloOptions& o) {
  if (refuse_empty_output("montecarlo", "-o/--output", o.output)) return 2;
  std::vector<CommandInput> inputs = o.config.empty()
                                         ? config_json_inputs(default_job_config(), default_job_data_directory())
                                         : config_inputs(o.config);
  if (!o.dispersion.empty()) inputs.push_back({o.dispersion, "the --dispersion file"});
  if (!o.limits.empty()) inputs.push_back({o.limits, "the --limits file"});
  if (refuse_output_over_input("montecarlo", o.output, inputs)) return 2;
  // MPI only under an MPI launcher (app/campaign_mpi.h); every rank reads the config itself.
  std::unique_ptr<MpiCampaignTransport> mpi;
  if (launched_by_mpi_launcher()) {
    try {
      mpi = std::make_unique<MpiCampaignTransport>();
    } catch (const std::exception& e) {
      std::cerr << e.what() << '\n';
      return 2;
    }
  }
  const bool root = mpi == nullptr || mpi->rank() == 0;
  const Setup setup = resolve_setup(o, root, mpi.get());
  if (setup.code != 0) {
    if (!setup.error.empty()) std::cerr << (mpi ? fmt::format("rank {}: ", mpi->rank()) : "") << setup.error << '\n';
    return setup.code;
  }
  CampaignJob job = make_job(o, setup.resolved.limits, mpi.get());
  job.interrupt_signal = &install_interrupt_handlers();
  const bool terminal = isatty(STDERR_FILENO) != 0;
  job.progress = progress_printer(terminal);
  if (root) print_plan(o, setup.resolved, mpi.get());
  const CampaignJobResult r = run_campaign_job(setup.resolved.campaign, job, mpi.get());
  if (!root) return r.exit_code;
  if (terminal) std::fprintf(stderr, "\n");
  if (r.exit_code == 2 || (r.exit_code == 1 && r.rows.empty())) {
    std::cerr << r.error << '\n';
    return r.exit_code;
  }
  print_result(o, r);
  return r.exit_code;
}

}  // namespace rlvsim::app
