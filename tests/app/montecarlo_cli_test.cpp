// `rlvsim montecarlo` end to end, through the binary (RLVSIM_BINARY), on a
// small point-mass campaign (4-6 runs of about 0.5-1 s):
//   - -j 2, and `mpirun -n 2` with 1 and with 2 threads per rank, write the
//     campaign file of -j 1 bit for bit (every /runs dataset but wall times)
//     on an uneven campaign (5 runs), the MPI ones record 2 ranks, and each
//     rank did at least one run, the two adding up to 5 (runs are dealt on
//     demand, rank r starting with run position r: sim/campaign/campaign_driver.h);
//   - a campaign killed with SIGKILL after two runs leaves a file whose
//     finished rows are readable, and --resume completes it to the file of an
//     uninterrupted run, bit for bit;
//   - --resume with another -n is refused (exit code 2) with a message;
//   - `rlvsim report` recognises the campaign file and prints the statistics,
//     the footprint and the limits; `rlvsim plot` draws its figures.
// Truth: every row is a function of (config, spec, index) alone
// (sim/campaign/campaign_driver.h), so equality is exact.
// mpirun: OpenMPI's, from openmpi-bin (scripts/setup.sh); as root it needs
// --allow-run-as-root. Without mpirun the MPI test fails, saying so.
// Sanitizer builds (scripts/run_sanitize.sh): OpenMPI never frees about
// 120 kB of what MPI_Init allocates, much of it in MCA plugins it has
// dlclose'd by exit, whose frames LeakSanitizer shows as "<unknown module>"
// and a suppression cannot name. The MPI ranks therefore run with
// detect_leaks=0 (said loudly); ASan's memory checks and UBSan stay on in
// them, and the leak check stays on for every run without mpirun.

#include <doctest/doctest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/app/cli_shell.h"
#include "io/campaign_reader.h"
#include "tests/campaign_compare.h"
#include "tests/test_temp_dir.h"

#if defined(__SANITIZE_ADDRESS__)
#define RLVSIM_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RLVSIM_TEST_ASAN 1
#endif
#endif

extern char** environ;

namespace {

using Result = rlvsim::test::ShellResult;
using rlvsim::test::shell;

Result run_rlvsim(const std::string& args) { return shell(std::string(RLVSIM_BINARY) + " " + args); }

const std::filesystem::path kTmp = rlvsim::test::temp_dir();

/// A small dispersion spec: two parameters, `runs` runs.
std::string spec_file(int runs) {
  const std::string path = (kTmp / ("spec_" + std::to_string(runs) + ".json")).string();
  std::ofstream(path) << R"json({"dispersion": {"runs": )json" << runs << R"json(, "base_seed": 99, "parameters": [
    {"path": "/mission/separation_dynamic_pressure_Pa", "distribution": "normal", "mean": 1.0, "sigma": 0.05, "mode": "scale"},
    {"path": "/mission/launch_azimuth_rad", "distribution": "normal", "mean": 0.0, "sigma": 0.003, "mode": "offset"}]},
    "limits": [{"output": "max_dynamic_pressure", "max": 60000.0, "description": "a limit every run breaks (test)"}]})json";
  return path;
}

std::string campaign_args(const std::string& spec, const std::string& out) {
  return "montecarlo --dynamics point_mass --dispersion " + spec + " -o " + out;
}

using rlvsim::test::check_same_runs;
using rlvsim::test::same_bits;

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

/// The runs of each rank as `rlvsim montecarlo` prints them ("  rank 1: 3 runs, ...").
std::vector<int> runs_per_rank(const std::string& output, int ranks) {
  std::vector<int> runs;
  for (int r = 0; r < ranks; ++r) {
    std::smatch m;
    const std::regex line("\\n  rank " + std::to_string(r) + ": ([0-9]+) runs,");
    runs.push_back(std::regex_search(output, m, line) ? std::stoi(m[1]) : -1);
  }
  return runs;
}

TEST_CASE("mpirun -n 2 rlvsim montecarlo gives the rows of -j 1, bit for bit, and shares the runs") {
  const Result which = shell("command -v mpirun");
  REQUIRE_MESSAGE(which.exit_code == 0, "mpirun is not installed (openmpi-bin, scripts/setup.sh): the MPI campaign "
                                        "of issue 6 cannot be tested");
  const std::string spec = spec_file(5);
  const std::string serial = (kTmp / "serial.h5").string();
  const Result one = run_rlvsim(campaign_args(spec, serial) + " -j 1");
  INFO(one.output);
  REQUIRE(one.exit_code == 0);
  const std::string threaded = (kTmp / "threads.h5").string();
  const Result two_threads = run_rlvsim(campaign_args(spec, threaded) + " -j 2");
  INFO(two_threads.output);
  REQUIRE(two_threads.exit_code == 0);
  check_same_runs(serial, threaded);
  // As root OpenMPI refuses to start without --allow-run-as-root (CI runs as root).
  const std::string root = ::geteuid() == 0 ? " --allow-run-as-root" : "";
  std::string environment;
#ifdef RLVSIM_TEST_ASAN
  MESSAGE("SANITIZER BUILD: the MPI ranks run with LeakSanitizer off (detect_leaks=0): OpenMPI leaks what MPI_Init "
          "allocates in plugins it unloads, which no suppression can name; ASan and UBSan stay on");
  const char* asan = std::getenv("ASAN_OPTIONS");
  environment = "ASAN_OPTIONS='" + std::string(asan != nullptr ? asan : "") + ":detect_leaks=0' ";
#endif
  for (const int threads : {1, 2}) {
    INFO("mpirun -n 2, -j " << threads);
    const std::string ranks = (kTmp / ("mpi_" + std::to_string(threads) + ".h5")).string();
    const Result two = shell(environment + "mpirun -n 2 --oversubscribe" + root + " " + RLVSIM_BINARY + " " +
                             campaign_args(spec, ranks) + " -j " + std::to_string(threads));
    INFO(two.output);
    REQUIRE(two.exit_code == 0);
    CHECK(two.output.find("2 MPI ranks") != std::string::npos);
    CHECK(two.output.find("with 2 rank(s) x " + std::to_string(threads) + " thread(s)") != std::string::npos);
    const std::vector<int> shares = runs_per_rank(two.output, 2);
    CHECK(shares[0] >= 1);
    CHECK(shares[1] >= 1);
    CHECK(shares[0] + shares[1] == 5);
    check_same_runs(serial, ranks);
    const rlvsim::CampaignReader r(ranks);
    CHECK(r.attribute_double("ranks") == 2.0);
    CHECK(r.strings("status") == std::vector<std::string>(5, "complete"));
  }
}

TEST_CASE("a campaign killed with SIGKILL resumes to the file of an uninterrupted run") {
  const std::string spec = spec_file(6);
  const std::string whole = (kTmp / "whole.h5").string(), killed = (kTmp / "killed.h5").string();
  const std::string log = (kTmp / "killed.log").string();
  {
    // Logs get a progress line per run (6 runs: every tenth rounds up to one), written after the row's flush.
    const std::vector<std::string> args = {RLVSIM_BINARY, "montecarlo", "--dynamics", "point_mass", "--dispersion",
                                           spec, "-o", killed, "-j", "1"};
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    pid_t pid = -1;
    REQUIRE(posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) == 0);
    posix_spawn_file_actions_destroy(&actions);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(300);
    bool two_done = false;
    while (std::chrono::steady_clock::now() < deadline) {
      if (read_text(log).find("runs 2/6") != std::string::npos) {
        two_done = true;
        break;
      }
      int status = 0;
      REQUIRE_MESSAGE(waitpid(pid, &status, WNOHANG) == 0, "the campaign ended before it was killed: " << read_text(log));
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    REQUIRE_MESSAGE(two_done, read_text(log));
    REQUIRE(kill(pid, SIGKILL) == 0);
    int status = 0;
    waitpid(pid, &status, 0);
    CHECK(WIFSIGNALED(status));
  }
  std::size_t finished = 0;
  {
    const rlvsim::CampaignReader r(killed);
    CHECK(r.attribute_string("campaign_status") == "running");
    for (const std::string& s : r.strings("status")) finished += s == "complete" ? 1 : 0;
    CHECK(finished >= 2);
    CHECK(finished < 6);
  }
  const Result refused = run_rlvsim(campaign_args(spec, killed) + " -n 7 --resume");
  CHECK(refused.exit_code == 2);
  CHECK(refused.output.find("it has 6 runs, this campaign 7") != std::string::npos);

  const Result resumed = run_rlvsim(campaign_args(spec, killed) + " -j 2 --resume");
  INFO(resumed.output);
  REQUIRE(resumed.exit_code == 0);
  CHECK(resumed.output.find(std::to_string(6 - finished) + " runs done now") != std::string::npos);
  const Result one_go = run_rlvsim(campaign_args(spec, whole) + " -j 2");
  REQUIRE(one_go.exit_code == 0);
  check_same_runs(whole, killed);
  CHECK(rlvsim::CampaignReader(killed).attribute_string("campaign_status") == "complete");

  // The report recognises the campaign; every run breaks the 60 kPa test limit.
  const Result report = run_rlvsim("report " + killed);
  INFO(report.output);
  CHECK(report.exit_code == 0);
  CHECK(report.output.find("status complete: 6 runs, 6 complete") != std::string::npos);
  CHECK(report.output.find("touch-down footprint") != std::string::npos);
  CHECK(report.output.find("max_dynamic_pressure <= 60000: 6 of 6 runs break it") != std::string::npos);
  CHECK(std::filesystem::exists(kTmp / "killed.report.md"));
  CHECK(std::filesystem::exists(kTmp / "killed.report.json"));
}

TEST_CASE("rlvsim plot draws a campaign's figures, and a kept run's as a run") {
  const std::string spec = spec_file(4);
  const std::string out = (kTmp / "plotted.h5").string();
  const Result run = run_rlvsim(campaign_args(spec, out) + " -j 2 --keep 1");
  INFO(run.output);
  REQUIRE(run.exit_code == 0);
  CHECK(run.output.find("kept trajectories: nominal, ") != std::string::npos);
  const std::filesystem::path plots = kTmp / "campaign_plots";
  const Result plot = run_rlvsim("plot " + out + " -d " + plots.string());
  INFO(plot.output);
  CHECK(plot.exit_code == 0);
  for (const char* fig : {"campaign_footprint.png", "campaign_histograms.png", "campaign_deflection_histograms.png",
                          "campaign_deflection_envelopes.png"}) {
    INFO(fig);
    REQUIRE(std::filesystem::exists(plots / fig));
    CHECK(std::filesystem::file_size(plots / fig) > 10000);  // a drawn PNG, not an empty file
  }
  const std::filesystem::path nominal = kTmp / "nominal_plots";
  const Result kept = run_rlvsim("plot " + out + " --run nominal -d " + nominal.string());
  INFO(kept.output);
  CHECK(kept.exit_code == 0);
  CHECK(std::distance(std::filesystem::directory_iterator(nominal), std::filesystem::directory_iterator{}) > 3);
  CHECK(run_rlvsim("plot " + out + " --run 77 -d " + nominal.string()).output.find("keeps no trajectory '77'") !=
        std::string::npos);
}
