// Faults during a run never lose data or pass silently.
// Truth: issue 7 ("Reliability"), parts 2 and 3:
//  - a run killed with SIGKILL leaves a file that TrajectoryReader and h5py
//    open, with status "incomplete" and every row up to its last flush (the
//    recorder flushes every second of wall time and at every event, the
//    writer every full block);
//  - SIGINT ends the run between two steps: exit code 130, status
//    "interrupted", rows complete up to the interruption time;
//  - solver failures (too much work, corrector convergence failure, a model
//    returning NaN) end with a message naming the time, the phase and the
//    state component at fault, and a partial file marked failed;
//  - output that cannot be written is reported before the run spends its time,
//    and a file that fills up stops the run at once, keeping a readable file;
//  - the same config gives bit-identical datasets on every run.
// The kill and interrupt tests spawn the rlvsim binary (RLVSIM_BINARY) on the
// WBRV mission with a 2 ms step bound (slow_mission_config: seconds), and
// signal it after it has flushed at least once past the start.

#include <doctest/doctest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/hdf5_reader.h"
#include "io/hdf5_writer.h"
#include "sim/run/job.h"
#include "solvers/cvode_integrator.h"
#include "tests/solvers/test_systems.h"
#include "tests/test_temp_dir.h"

extern char** environ;

namespace {

const std::string kWbrvDir = std::string(RLVSIM_SOURCE_DIR) + "/config/wbrv";

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

/// Starts argv[0] with stdout and stderr into log_path; returns the pid.
pid_t spawn(const std::vector<std::string>& args, const std::string& log_path) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int error = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  REQUIRE_MESSAGE(error == 0, "cannot start " << args[0] << ": " << std::strerror(error));
  return pid;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Waits until the file has grown past its size at creation (a flush after the
/// first rows), then `extra` longer; fails after 120 s.
void wait_for_growth(const std::filesystem::path& file, pid_t pid, std::chrono::milliseconds extra) {
  using namespace std::chrono;
  const auto deadline = steady_clock::now() + seconds(120);
  std::uintmax_t first_size = 0;
  while (steady_clock::now() < deadline) {
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(file, ec);
    if (!ec && first_size == 0) first_size = size;
    if (!ec && first_size != 0 && size > first_size) break;
    int status = 0;
    REQUIRE_MESSAGE(waitpid(pid, &status, WNOHANG) == 0, "the run ended before it was signalled");
    std::this_thread::sleep_for(milliseconds(50));
  }
  std::this_thread::sleep_for(extra);
}

/// The calm mission with BDF's step bounded at 2 ms (533,595 steps, 3 s here
/// against 0.25 s for the default job), so that a signal sent once the file
/// has grown lands mid-integration on any machine: the default job's
/// integration now ends before 0.3 s, and a SIGINT after it (while the output
/// thread drains) rightly leaves a complete run. A folder of links to the
/// mission's data with the changed config beside them (paths in a config are
/// relative to its folder).
std::string slow_mission_config() {
  const std::filesystem::path dir = rlvsim::test::temp_dir() / "slow_mission";
  std::filesystem::create_directories(dir);
  for (const auto& entry : std::filesystem::directory_iterator(kWbrvDir)) {
    const std::filesystem::path link = dir / entry.path().filename();
    std::error_code ec;
    if (!std::filesystem::exists(std::filesystem::symlink_status(link))) std::filesystem::create_symlink(entry.path(), link, ec);
  }
  nlohmann::json config = read_json(kWbrvDir + "/mission_calm.json");
  config["solver"]["max_step_s"] = 0.002;
  const std::filesystem::path path = dir / "mission_slow.json";
  std::ofstream(path) << config.dump(1);
  return path.string();
}

bool have_h5py() { return std::system("/usr/bin/python3 -c 'import h5py' >/dev/null 2>&1") == 0; }

/// h5py opens the file, every /trajectory dataset has `rows` rows, the status starts with `status`.
void check_with_h5py(const std::string& path, std::size_t rows, const std::string& status) {
  if (!have_h5py()) {
    MESSAGE("skipped the h5py check: /usr/bin/python3 with h5py is not available");
    return;
  }
  const std::string script = (rlvsim::test::temp_dir() / "check_file.py").string();
  std::ofstream(script) << "import sys, h5py\n"
                           "f = h5py.File(sys.argv[1], 'r')\n"
                           "n = {f['trajectory'][k].shape[0] for k in f['trajectory']}\n"
                           "assert n == {int(sys.argv[2])}, n\n"
                           "s = f.attrs['status']\n"
                           "s = s.decode() if isinstance(s, bytes) else s\n"
                           "assert s.startswith(sys.argv[3]), s\n"
                           "assert (f['trajectory/time'][1:] > f['trajectory/time'][:-1]).all()\n";
  const std::string command = "/usr/bin/python3 '" + script + "' '" + path + "' " + std::to_string(rows) + " '" + status + "'";
  CHECK(std::system(command.c_str()) == 0);
}

/// Rows strictly increasing in time from 0, every value finite.
void check_rows(const rlvsim::TrajectoryReader& reader) {
  const std::vector<double> time = reader.read("time");
  REQUIRE(!time.empty());
  CHECK(time.front() == 0.0);
  for (std::size_t i = 1; i < time.size(); ++i) REQUIRE(time[i] > time[i - 1]);
  for (const std::string& name : reader.signal_names()) {
    for (double v : reader.read(name)) REQUIRE(std::isfinite(v));
  }
}

struct JobRun {
  rlvsim::JobResult result;
  std::string log;
};

JobRun run_job(const nlohmann::json& config, const std::string& base, const std::string& out,
               const std::atomic<int>* interrupt = nullptr) {
  rlvsim::JobOptions options;
  options.output_path = out;
  options.interrupt_signal = interrupt;
  std::ostringstream log;
  JobRun r{rlvsim::run_job(config, base, options, log), ""};
  r.log = log.str();
  return r;
}

}  // namespace

TEST_CASE("a run killed with SIGKILL leaves a readable file with every flushed row, marked incomplete") {
  const std::filesystem::path out = rlvsim::test::temp_dir() / "killed.h5";
  std::filesystem::remove(out);
  const std::string log = (rlvsim::test::temp_dir() / "killed.log").string();
  // The slow mission (slow_mission_config) at 100 Hz output: signalled mid-integration.
  const pid_t pid = spawn({RLVSIM_BINARY, "run", slow_mission_config(), "-o", out.string(), "--output-rate", "100"}, log);
  wait_for_growth(out, pid, std::chrono::milliseconds(300));
  REQUIRE(kill(pid, SIGKILL) == 0);
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  REQUIRE(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGKILL);

  const rlvsim::TrajectoryReader reader(out.string());
  CHECK(reader.root_attribute_string("status") == "incomplete");
  CHECK(reader.root_attribute_string("config").has_value());
  check_rows(reader);
  // The file grew past its first flush (the row at t = 0): later rows are there.
  CHECK(reader.rows() > 1);
  for (const auto& event : reader.events()) CHECK(event.time <= reader.read("time").back());
  MESSAGE("killed at t = " << reader.read("time").back() << " s with " << reader.rows() << " rows");
  check_with_h5py(out.string(), reader.rows(), "incomplete");
}

TEST_CASE("SIGINT ends the run cleanly: exit code 130, rows complete up to then, status interrupted") {
  const std::filesystem::path out = rlvsim::test::temp_dir() / "interrupted.h5";
  std::filesystem::remove(out);
  const std::string log = (rlvsim::test::temp_dir() / "interrupted.log").string();
  // The slow mission (slow_mission_config) at 100 Hz output: signalled mid-integration.
  const pid_t pid = spawn({RLVSIM_BINARY, "run", slow_mission_config(), "-o", out.string(), "--output-rate", "100"}, log);
  wait_for_growth(out, pid, std::chrono::milliseconds(300));
  REQUIRE(kill(pid, SIGINT) == 0);
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  INFO(read_text(log));
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 130);
  CHECK(read_text(log).find("run interrupted: t = ") != std::string::npos);

  const rlvsim::TrajectoryReader reader(out.string());
  CHECK(reader.root_attribute_string("status") == "interrupted");
  check_rows(reader);
  const std::vector<double> time = reader.read("time");
  CHECK(reader.root_attribute_double("interrupted_at_s") == time.back());
  CHECK(reader.root_attribute_long("solver_steps").value_or(0) > 0);
  // Every grid row up to the interruption is there (0.01 s output grid).
  std::size_t grid_rows = 0;
  for (double t : time) grid_rows += std::abs(t * 100.0 - std::round(t * 100.0)) < 1e-6 ? 1 : 0;
  CHECK(grid_rows == static_cast<std::size_t>(std::floor(time.back() * 100.0 + 1e-6)) + 1);
  check_with_h5py(out.string(), reader.rows(), "interrupted");
}

TEST_CASE("an interrupt flag set before the run stops it at the start, for every integrator") {
  for (const char* integrator : {"bdf", "rk4"}) {
    auto c = read_json(std::string(RLVSIM_SOURCE_DIR) + "/validation/nesc/atmos_09.json");
    c["solver"]["integrator"] = integrator;
    const std::atomic<int> flag{SIGTERM};
    const std::string out = (rlvsim::test::temp_dir() / "interrupted_in_process.h5").string();
    const JobRun r = run_job(c, "", out, &flag);
    INFO(integrator << ": " << r.log);
    CHECK(r.result.exit_code == 128 + SIGTERM);
    CHECK(r.result.status == "interrupted");
    const rlvsim::TrajectoryReader reader(out);
    CHECK(reader.root_attribute_string("status") == "interrupted");
    CHECK(reader.rows() == 1);
  }
}

TEST_CASE("too many steps ends the run naming the time, the phase and the state component, file marked failed") {
  auto c = read_json(std::string(RLVSIM_SOURCE_DIR) + "/validation/nesc/atmos_09.json");
  c["solver"]["max_steps"] = 3;
  c["output"]["interval_s"] = 5.0;
  const std::string out = (rlvsim::test::temp_dir() / "too_much_work.h5").string();
  const JobRun r = run_job(c, "", out);
  INFO(r.log);
  CHECK(r.result.exit_code == 1);
  CHECK(r.log.find("run failed: t = ") != std::string::npos);
  CHECK(r.log.find("phase flight") != std::string::npos);
  CHECK(r.log.find("CV_TOO_MUCH_WORK") != std::string::npos);
  CHECK(r.log.find("largest weighted local error in state ") != std::string::npos);
  const rlvsim::TrajectoryReader reader(out);
  const auto status = reader.root_attribute_string("status");
  REQUIRE(status.has_value());
  CHECK(status->rfind("failed: t = ", 0) == 0);
  CHECK(reader.rows() >= 1);
}

TEST_CASE("a corrector that cannot converge ends the run naming the time, the phase and the state component") {
  // dy/dt = +1 below y = 0.5 and -1 above: no implicit step can land on either
  // side, so Newton fails at every step size (a sliding mode).
  rlvsim::test::LambdaSystem system;
  system.n = 2;
  system.phase = "sliding";
  system.f = [](double, std::span<const double> y, std::span<double> ydot) {
    ydot[0] = 1.0;
    ydot[1] = y[1] < 0.5 ? 1.0 : -1.0;
    return rlvsim::RhsStatus::kOk;
  };
  rlvsim::IntegratorSettings settings;
  settings.output_interval = 0.1;
  settings.max_steps = 20000;
  rlvsim::test::Recorder sink;
  std::vector<double> y = {0.0, 0.0};
  const rlvsim::RunResult r = rlvsim::CvodeIntegrator(settings).integrate(system, 0.0, y, 10.0, sink);
  INFO(r.message);
  REQUIRE_FALSE(r.success);
  CHECK(r.message.rfind("t = 0.5", 0) == 0);
  CHECK(r.message.find("phase sliding") != std::string::npos);
  // CVODE ends a sliding mode by shrinking the step until max_steps, or by
  // repeated corrector or error-test failures: any of them, named.
  const bool named_flag = r.message.find("CV_CONV_FAILURE") != std::string::npos ||
                          r.message.find("CV_ERR_FAILURE") != std::string::npos ||
                          r.message.find("CV_TOO_MUCH_WORK") != std::string::npos;
  CHECK(named_flag);
  CHECK(r.message.find("state y[1]") != std::string::npos);
}

TEST_CASE("a model returning NaN mid-mission names the time, the phase and the state block, file marked failed") {
  auto c = read_json(kWbrvDir + "/mission_calm.json");
  c["fault"] = {{"signal", "gravity"}, {"time_s", 20.0}};
  const std::string out = (rlvsim::test::temp_dir() / "mission_nan.h5").string();
  const JobRun r = run_job(c, kWbrvDir, out);
  INFO(r.log);
  CHECK(r.result.exit_code == 1);
  CHECK(r.log.find("t = 20") != std::string::npos);
  CHECK(r.log.find("phase ") != std::string::npos);
  CHECK(r.log.find("velocity_eci") != std::string::npos);
  const rlvsim::TrajectoryReader reader(out);
  const auto status = reader.root_attribute_string("status");
  REQUIRE(status.has_value());
  CHECK(status->rfind("failed: t = 20", 0) == 0);
  check_rows(reader);
  CHECK(reader.read("time").back() <= 20.0);
  CHECK(reader.read("time").back() > 19.8);
}

TEST_CASE("output that cannot be written is reported before the first step") {
  const auto c = read_json(std::string(RLVSIM_SOURCE_DIR) + "/validation/nesc/atmos_09.json");
  SUBCASE("a full disk (/dev/full)") {
    const JobRun r = run_job(c, "", "/dev/full");
    INFO(r.log);
    CHECK(r.result.exit_code == 1);
    CHECK(r.log.rfind("output error: ", 0) == 0);
    CHECK(r.log.find("/dev/full") != std::string::npos);
    CHECK(r.result.run.stats.steps == 0);
  }
  SUBCASE("a read-only file system (/proc)") {
    const JobRun r = run_job(c, "", "/proc/rlvsim_out.h5");
    INFO(r.log);
    CHECK(r.result.exit_code == 1);
    CHECK(r.log.find("/proc/rlvsim_out.h5") != std::string::npos);
    CHECK(r.result.run.stats.steps == 0);
  }
  SUBCASE("a run larger than the free space") {
    auto big = c;
    big["stop"]["time_s"] = 1e9;
    big["output"]["interval_s"] = 1e-3;
    const std::string out = (rlvsim::test::temp_dir() / "too_big.h5").string();
    const JobRun r = run_job(big, "", out);
    INFO(r.log);
    CHECK(r.result.exit_code == 1);
    CHECK(r.log.find("MB free") != std::string::npos);
    CHECK(r.result.run.stats.steps == 0);
    CHECK_FALSE(std::filesystem::exists(out));
  }
}

TEST_CASE("a file that fills up mid-run stops the run at once and stays readable") {
  // The file size limit (ulimit -f, with SIGXFSZ ignored) stands for a full
  // disk: the writer's room check sees it before HDF5 writes a block.
  const std::filesystem::path out = rlvsim::test::temp_dir() / "filled_up.h5";
  std::filesystem::remove(out);
  const std::string log = (rlvsim::test::temp_dir() / "filled_up.log").string();
  const std::string command = "trap '' XFSZ; ulimit -f 12000; exec '" + std::string(RLVSIM_BINARY) + "' run '" +
                              kWbrvDir + "/mission_calm.json' -o '" + out.string() + "'";
  const pid_t pid = spawn({"/bin/bash", "-c", command}, log);
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  const std::string text = read_text(log);
  INFO(text);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 1);
  CHECK(text.find("output error at t = ") != std::string::npos);
  CHECK(text.find("no room for rows") != std::string::npos);
  const rlvsim::TrajectoryReader reader(out.string());
  check_rows(reader);
  CHECK(reader.rows() >= rlvsim::TrajectoryWriter::kDefaultBlockRows);  // the first block fits 12 MB, the second not
  const auto file_status = reader.root_attribute_string("status");
  REQUIRE(file_status.has_value());
  CHECK(file_status->rfind("failed: output error at t = ", 0) == 0);
  check_with_h5py(out.string(), reader.rows(), "failed: output error at t = ");
}

TEST_CASE("the same config gives bit-identical datasets and events on every run") {
  struct Case {
    std::string name;
    nlohmann::json config;
    std::string base;
  };
  auto mission = read_json(kWbrvDir + "/mission.json");
  mission["stop"]["time_s"] = 60.0;  // lift-off, burn and the wind: every model, seeded noise included
  const std::vector<Case> cases = {
      {"nesc_09", read_json(std::string(RLVSIM_SOURCE_DIR) + "/validation/nesc/atmos_09.json"), ""},
      {"wbrv_60s", mission, kWbrvDir},
  };
  for (const Case& k : cases) {
    CAPTURE(k.name);
    const std::string a = (rlvsim::test::temp_dir() / ("determinism_a_" + k.name + ".h5")).string();
    const std::string b = (rlvsim::test::temp_dir() / ("determinism_b_" + k.name + ".h5")).string();
    REQUIRE(run_job(k.config, k.base, a).result.exit_code == 0);
    REQUIRE(run_job(k.config, k.base, b).result.exit_code == 0);
    const rlvsim::TrajectoryReader ra(a), rb(b);
    REQUIRE(ra.signal_names() == rb.signal_names());
    REQUIRE(ra.rows() == rb.rows());
    REQUIRE(ra.rows() > 100);
    for (const std::string& name : ra.signal_names()) {
      const std::vector<double> va = ra.read(name), vb = rb.read(name);
      CAPTURE(name);
      REQUIRE(va.size() == vb.size());
      CHECK(std::memcmp(va.data(), vb.data(), va.size() * sizeof(double)) == 0);
    }
    const auto ea = ra.events(), eb = rb.events();
    REQUIRE(ea.size() == eb.size());
    for (std::size_t i = 0; i < ea.size(); ++i) {
      CHECK(ea[i].name == eb[i].name);
      CHECK(std::memcmp(&ea[i].time, &eb[i].time, sizeof(double)) == 0);
      CHECK(std::memcmp(ea[i].state.data(), eb[i].state.data(), ea[i].state.size() * sizeof(double)) == 0);
    }
    for (const char* key : {"config", "status", "integrator", "rlvsim_version"}) {
      CHECK(ra.root_attribute_string(key) == rb.root_attribute_string(key));
    }
    for (const char* key : {"solver_steps", "solver_rhs_evaluations", "solver_jacobian_evaluations"}) {
      CHECK(ra.root_attribute_long(key) == rb.root_attribute_long(key));
    }
  }
}
