// Throughput of a Monte Carlo campaign (issue 6 benchmark; not a test):
//   - the same campaign of N runs on 1 and on 2 threads (run_campaign, in this
//     process): runs/s and their ratio (target: at least 1.8);
//   - the same through the rlvsim program with 1 process and under
//     `mpirun -n 2 ... -j 1` (if mpirun is found; --no-mpi skips it): the
//     campaign's own wall time as it prints it (MPI start-up excluded) and
//     the whole command's, and their ratios (target: at least 1.8);
//   - the projected time of 1000 runs on this machine at the 2-thread rate
//     (target: 2 min for 1000 runs of the full mission);
//   - under mpirun, each rank's runs, their summed time and when its last row
//     came in, as rlvsim prints them (how evenly the runs were dealt);
//   - the machine's own ceiling for two workers (if the rlvsim program is
//     found): the same 1-thread campaign of runs/2 runs as one process alone,
//     then as two processes at once, sharing nothing; 2 x alone / together is
//     the most any 2-worker campaign can gain on this machine at this time
//     (the two cores slow each other through shared caches, memory and clock).
// With --repeat R every measurement is made R times, interleaved (1 thread,
// 2 threads, 1 process, 2 ranks, then again), and the medians are reported:
// on a machine shared with other work single timings scatter.
//
//   bench_campaign [--runs 8] [--repeat 1] [--dynamics six_dof|point_mass] [--no-mpi] [--json FILE]
//
// Default: the default mission (config/wbrv/mission.json) with its
// dispersion spec (config/wbrv/dispersion.json), in 6-DOF. The rlvsim
// program is taken from this program's folder (the build folder).

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <string>
#include <thread>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "bench/bench_shell.h"
#include "io/config_reader.h"
#include "sim/campaign/campaign.h"

namespace {

using Clock = std::chrono::steady_clock;
const std::string kData = std::string(RLVSIM_SOURCE_DIR_BENCH) + "/config/wbrv";

using rlvsim::bench::Shell;
using rlvsim::bench::shell;

/// The campaign's wall time as `rlvsim montecarlo` prints it ("... in 12.3 s (0.65 runs/s)").
double campaign_seconds(const std::string& output) {
  static const std::regex pattern(R"( in ([0-9.]+) s \(([0-9.]+) runs/s\))");
  std::smatch m;
  return std::regex_search(output, m, pattern) ? std::stod(m[1]) : -1.0;
}

/// The per-rank lines of `rlvsim montecarlo` under mpirun ("  rank 1: 12 runs, ...").
std::string rank_lines(const std::string& output) {
  static const std::regex pattern(R"((^|\n)(  rank [0-9]+: [^\n]*))");
  std::string lines;
  for (auto it = std::sregex_iterator(output.begin(), output.end(), pattern); it != std::sregex_iterator(); ++it) {
    lines += "  " + (*it)[2].str() + "\n";
  }
  return lines;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 == 1 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench_campaign: Monte Carlo campaign throughput, threads and MPI ranks"};
  long runs = 8;
  int repeat = 1;
  std::string dynamics = "six_dof", json_path;
  bool no_mpi = false;
  app.add_option("--runs", runs, "runs per measurement")->check(CLI::PositiveNumber);
  app.add_option("--repeat", repeat, "make every measurement this many times and report the medians")
      ->check(CLI::PositiveNumber);
  app.add_option("--dynamics", dynamics, "six_dof (the full mission) or point_mass")
      ->check(CLI::IsMember({"six_dof", "point_mass"}));
  app.add_flag("--no-mpi", no_mpi, "skip the mpirun measurement");
  app.add_option("--json", json_path, "write the numbers as JSON");
  CLI11_PARSE(app, argc, argv);

  nlohmann::json config = rlvsim::read_json_file(kData + "/mission.json");
  config["dynamics"] = dynamics;
  const nlohmann::json spec_file = rlvsim::read_json_file(kData + "/dispersion.json");
  const rlvsim::Campaign campaign = rlvsim::make_campaign(
      config, kData, rlvsim::parse_dispersion(rlvsim::ConfigNode(spec_file.at("dispersion"), "/dispersion")));
  std::cout << fmt::format("bench_campaign: {} runs of config/wbrv/mission.json ({}), {} dispersed parameters, "
                           "{} cores, {} repeat(s)\n",
                           runs, dynamics, campaign.spec.parameters.size(), std::thread::hardware_concurrency(),
                           repeat);
  nlohmann::json out;
  out["runs"] = runs;
  out["dynamics"] = dynamics;
  out["repeat"] = repeat;

  const std::filesystem::path rlvsim_exe = std::filesystem::read_symlink("/proc/self/exe").parent_path() / "rlvsim";
  const bool have_mpirun = shell("command -v mpirun").exit_code == 0;
  const bool mpi = !no_mpi && have_mpirun && std::filesystem::exists(rlvsim_exe);
  const std::filesystem::path tmp = std::filesystem::temp_directory_path() / ("bench_campaign_" + std::to_string(getpid()));
  const std::string args = fmt::format(" montecarlo --dynamics {} -n {} -j 1 -o ", dynamics, runs);
  const std::string root = ::geteuid() == 0 ? " --allow-run-as-root" : "";

  // Wall times [s] of each repeat: threads 1 and 2; 1 process and 2 ranks, campaign and command.
  std::vector<double> thread_s[3], one_campaign_s, one_command_s, two_campaign_s, two_command_s, ceiling;
  const bool have_rlvsim = std::filesystem::exists(rlvsim_exe);
  const long half = std::max(1L, runs / 2);
  bool mpi_failed = false;
  for (int round = 1; round <= repeat; ++round) {
    if (repeat > 1) std::cout << fmt::format(" repeat {}:\n", round);
    for (int threads : {1, 2}) {
      rlvsim::CampaignOptions o;
      o.runs = runs;
      o.threads = threads;
      const auto start = Clock::now();
      const rlvsim::CampaignResult r = rlvsim::run_campaign(campaign, o);
      const double wall = std::chrono::duration<double>(Clock::now() - start).count();
      thread_s[threads].push_back(wall);
      std::cout << fmt::format("  threads {}: {:.2f} s, {:.3f} runs/s, {} failed\n", threads, wall, runs / wall,
                               r.failed);
    }
    if (have_rlvsim) {
      std::filesystem::create_directories(tmp);
      const std::string half_args = fmt::format(" montecarlo --dynamics {} -n {} -j 1 -o ", dynamics, half);
      const std::string a = rlvsim_exe.string() + half_args + (tmp / "alone_a.h5").string() + " >/dev/null 2>&1";
      const std::string b = rlvsim_exe.string() + half_args + (tmp / "alone_b.h5").string() + " >/dev/null 2>&1";
      const Shell alone = shell(a);
      const Shell together = shell(a + " & " + b + " & wait");
      std::filesystem::remove_all(tmp);
      if (alone.exit_code == 0 && together.exit_code == 0) {
        ceiling.push_back(2.0 * alone.wall_s / together.wall_s);
        std::cout << fmt::format("  machine ceiling: {} runs in one process alone {:.2f} s, two such processes at "
                                 "once {:.2f} s: {:.2f} x\n",
                                 half, alone.wall_s, together.wall_s, ceiling.back());
      }
    }
    if (!mpi || mpi_failed) continue;
    std::filesystem::create_directories(tmp);
    const Shell one = shell(rlvsim_exe.string() + args + (tmp / "one.h5").string());
    const Shell two = shell("mpirun -n 2 --oversubscribe" + root + " " + rlvsim_exe.string() + args +
                            (tmp / "two.h5").string());
    std::filesystem::remove_all(tmp);
    if (one.exit_code != 0 || two.exit_code != 0) {
      std::cout << "  MPI measurement failed:\n" << one.output << two.output;
      mpi_failed = true;
      continue;
    }
    const double c1 = campaign_seconds(one.output), c2 = campaign_seconds(two.output);
    one_campaign_s.push_back(c1);
    one_command_s.push_back(one.wall_s);
    two_campaign_s.push_back(c2);
    two_command_s.push_back(two.wall_s);
    std::cout << fmt::format("  1 process, 1 thread: campaign {:.2f} s ({:.3f} runs/s), command {:.2f} s\n", c1,
                             runs / c1, one.wall_s);
    std::cout << fmt::format("  mpirun -n 2, 1 thread each: campaign {:.2f} s ({:.3f} runs/s), command {:.2f} s\n",
                             c2, runs / c2, two.wall_s);
    std::cout << rank_lines(two.output);
    out["mpi_rank_lines"].push_back(rank_lines(two.output));
  }

  const double t1 = median(thread_s[1]), t2 = median(thread_s[2]);
  if (repeat > 1) std::cout << fmt::format(" medians of {} repeats:\n", repeat);
  std::cout << fmt::format("  threads 1: {:.2f} s, {:.3f} runs/s; threads 2: {:.2f} s, {:.3f} runs/s\n", t1,
                           runs / t1, t2, runs / t2);
  const double thread_ratio = t1 / t2;
  std::cout << fmt::format("  2 threads / 1 thread: {:.2f} x (target >= 1.8)\n", thread_ratio);
  if (!ceiling.empty()) {
    const double c = median(ceiling);
    std::cout << fmt::format("  machine ceiling for 2 workers (independent processes): {:.2f} x; 2 threads reach "
                             "{:.0f} % of it\n",
                             c, 100.0 * thread_ratio / c);
    out["machine_ceiling"] = {{"ratio", c}, {"all_ratios", ceiling}, {"runs_per_process", half}};
  }
  for (int threads : {1, 2}) {
    const double wall = median(thread_s[threads]);
    out[fmt::format("threads_{}", threads)] = {{"wall_s", wall}, {"runs_per_s", runs / wall},
                                               {"all_wall_s", thread_s[threads]}};
  }
  out["thread_ratio"] = thread_ratio;
  const double projected = 1000.0 / (runs / t2);
  std::cout << fmt::format("  1000 runs at the 2-thread rate: {:.0f} s = {:.1f} min (target 2 min)\n", projected,
                           projected / 60.0);
  out["projected_1000_runs_s"] = projected;

  if (!one_campaign_s.empty()) {
    const double c1 = median(one_campaign_s), c2 = median(two_campaign_s);
    const double w1 = median(one_command_s), w2 = median(two_command_s);
    std::cout << fmt::format("  1 process, 1 thread: campaign {:.2f} s ({:.3f} runs/s), command {:.2f} s\n", c1,
                             runs / c1, w1);
    std::cout << fmt::format("  mpirun -n 2, 1 thread each: campaign {:.2f} s ({:.3f} runs/s), command {:.2f} s\n",
                             c2, runs / c2, w2);
    std::cout << fmt::format("  2 ranks / 1 rank: {:.2f} x campaign, {:.2f} x command (target >= 1.8)\n", c1 / c2,
                             w1 / w2);
    out["mpi"] = {{"one_rank_campaign_s", c1}, {"two_ranks_campaign_s", c2},
                  {"one_rank_command_s", w1}, {"two_ranks_command_s", w2},
                  {"ratio_campaign", c1 / c2}, {"ratio_command", w1 / w2},
                  {"all_one_rank_campaign_s", one_campaign_s}, {"all_two_ranks_campaign_s", two_campaign_s},
                  {"all_one_rank_command_s", one_command_s}, {"all_two_ranks_command_s", two_command_s}};
  } else if (!no_mpi && !mpi) {
    std::cout << "  MPI: skipped (" << (have_mpirun ? rlvsim_exe.string() + " not found" : "no mpirun") << "); by hand: "
              << "mpirun -n 2 --oversubscribe build/rlvsim montecarlo -n " << runs << " -j 1 -o two.h5\n";
  }
  if (!json_path.empty()) std::ofstream(json_path) << out.dump(2) << '\n';
  return mpi_failed ? 1 : 0;
}
