#include "app/montecarlo_command.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <fmt/format.h>

#include "io/config_reader.h"
#include "sim/campaign.h"
#include "sim/default_config.h"
#include "sim/job.h"

namespace rlvsim::app {

namespace {

std::atomic<int> g_campaign_interrupt{0};
extern "C" void on_campaign_interrupt(int signal_number) { g_campaign_interrupt.store(signal_number); }

/// Ctrl-C (or SIGTERM) stops the campaign cleanly; a second one kills at once.
void install_campaign_interrupt_handlers() {
  struct sigaction action {};
  action.sa_handler = on_campaign_interrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

std::string folder_of(const std::string& file) {
  return std::filesystem::absolute(std::filesystem::path(file)).parent_path().string();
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
  return sub;
}

int run_montecarlo_command(const MonteCarloOptions& o) {
  Campaign campaign;
  std::string spec_source;
  try {
    nlohmann::json config;
    std::string base;
    if (o.config.empty()) {
      config = default_job_config();
      base = default_job_data_directory();
    } else {
      config = read_json_file(o.config);
      base = folder_of(o.config);
    }
    nlohmann::json spec_file;
    if (!o.dispersion.empty()) {
      spec_file = read_json_file(o.dispersion);
      spec_source = o.dispersion;
    } else if (config.is_object() && config.contains("dispersion")) {
      spec_file = config;
      spec_source = o.config;
    } else if (o.config.empty()) {
      spec_source = base + "/dispersion.json";
      spec_file = read_json_file(spec_source);
    } else {
      throw ConfigError("/dispersion", "no dispersion spec: give --dispersion FILE or a \"dispersion\" section in " +
                                           o.config);
    }
    if (!spec_file.is_object() || !spec_file.contains("dispersion")) {
      throw ConfigError("/dispersion", "missing required key in " + spec_source);
    }
    DispersionSpec spec;
    try {
      spec = parse_dispersion(ConfigNode(spec_file.at("dispersion"), "/dispersion"));
    } catch (const ConfigError& e) {
      throw ConfigError(e.path() + " (" + spec_source + ")", e.message());
    }
    JobOverrides overrides;
    if (!o.dynamics.empty()) overrides.dynamics = o.dynamics;
    config = apply_overrides(std::move(config), overrides);
    campaign = make_campaign(std::move(config), base, std::move(spec));
  } catch (const ConfigError& e) {
    std::cerr << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "config error: " << e.what() << '\n';
    return 2;
  }
  {
    // Fail before the campaign spends its time if the file cannot be created.
    std::ofstream probe(o.output, std::ios::app);
    if (!probe) {
      std::cerr << "output error: cannot create '" << o.output << "'\n";
      return 1;
    }
  }

  CampaignOptions co;
  co.runs = o.runs;
  co.threads = o.threads;
  co.interrupt_signal = &g_campaign_interrupt;
  install_campaign_interrupt_handlers();
  const bool terminal = isatty(STDERR_FILENO) != 0;
  const std::size_t total = static_cast<std::size_t>(o.runs > 0 ? o.runs : campaign.spec.runs);
  std::size_t next_report = 0;
  co.progress = [&](const CampaignProgress& p) {
    const double left = p.done > 0 ? p.elapsed_s / static_cast<double>(p.done) * static_cast<double>(p.total - p.done)
                                   : -1.0;
    const std::string line = fmt::format("  runs {}/{}, {} failed, {:.2f} runs/s, {} left", p.done, p.total, p.failed,
                                         p.done / std::max(p.elapsed_s, 1e-9), format_duration(left));
    if (terminal) {
      std::fprintf(stderr, "\r%-72s", line.c_str());
      std::fflush(stderr);
    } else if (p.done >= next_report || p.done == p.total) {
      // Logs get a line every tenth of the campaign.
      std::fprintf(stderr, "%s\n", line.c_str());
      next_report = p.done + std::max<std::size_t>(1, p.total / 10);
    }
  };
  std::cout << fmt::format("campaign: {} runs of {} ({} dispersed parameters from {}, base seed {})\n", total,
                           o.config.empty() ? std::string(kDefaultConfigName) : o.config,
                           campaign.spec.parameters.size(), spec_source, campaign.spec.base_seed);
  const CampaignResult r = run_campaign(campaign, co);
  if (terminal) std::fprintf(stderr, "\n");
  try {
    write_campaign_file(o.output, campaign, r);
  } catch (const std::exception& e) {
    std::cerr << "output error: " << e.what() << '\n';
    return 1;
  }
  std::size_t complete = 0, shown = 0;
  for (const CampaignRow& row : r.rows) {
    if (row.status == "complete") ++complete;
    if (row.status == "failed" && shown < 5) {
      std::cerr << "run " << row.index << " failed: " << row.error << '\n';
      ++shown;
    }
  }
  std::cout << fmt::format("{} runs complete, {} failed{} with {} threads in {:.1f} s ({:.2f} runs/s)\noutput: {}\n",
                           complete, r.failed, r.interrupted ? ", campaign interrupted" : "", r.threads, r.wall_time_s,
                           static_cast<double>(complete + r.failed) / std::max(r.wall_time_s, 1e-9), o.output);
  if (r.interrupted) return 128 + g_campaign_interrupt.load();
  return complete == 0 ? 1 : 0;
}

}  // namespace rlvsim::app
