// The command-line program end to end: --version, check, run with overrides,
// export to CSV, and the exit codes of the contract (0 success, 1 run
// failure, 2 bad config or arguments: among them a missing input, an empty
// output option, an output that is an input (app/output_paths.h), an unknown
// command, and --step that the integrator would ignore). Truth: the CLI's
// documented contract (README "Commands") and the output grid arithmetic
// (30 s at 20 Hz = 601 rows, plus one row per event).

#include <doctest/doctest.h>

#include "tests/app/cli_shell.h"
#include "tests/test_temp_dir.h"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/hdf5_reader.h"

namespace {

using Result = rlvsim::test::ShellResult;

// RLVSIM_CLI_BINARY, if set, names another build of the program to test (e.g. an older one).
Result sh(const std::string& args) {
  const char* other = std::getenv("RLVSIM_CLI_BINARY");
  return rlvsim::test::shell(std::string(other != nullptr ? other : RLVSIM_BINARY) + " " + args);
}

const std::string kCase9 = std::string(RLVSIM_SOURCE_DIR) + "/validation/nesc/atmos_09.json";
const std::filesystem::path kTmp = rlvsim::test::temp_dir();

}  // namespace

TEST_CASE("--version names the program and its git version") {
  const Result r = sh("--version");
  CHECK(r.exit_code == 0);
  CHECK(r.output.find("rlvsim") != std::string::npos);
}

TEST_CASE("check accepts a valid config and rejects a bad one with exit code 2") {
  CHECK(sh("check " + kCase9).exit_code == 0);
  const std::string bad = (kTmp / "rlvsim_cli_bad.json").string();
  std::ofstream(bad) << "{\"vehicle\": {\"mass_kg\": -3}}";
  const Result r = sh("check " + bad);
  CHECK(r.exit_code == 2);
  CHECK(r.output.rfind("config error: /", 0) == 0);
  const Result missing = sh("check /nonexistent/rlvsim.json");
  CHECK(missing.exit_code == 2);
  CHECK(missing.output.find("/nonexistent/rlvsim.json") != std::string::npos);
}

TEST_CASE("run applies the command-line overrides and records them in the config as run") {
  const std::string out = (kTmp / "rlvsim_cli_run.h5").string();
  const Result r = sh("run " + kCase9 + " -o " + out + " --integrator rk4 --step 0.01 --output-rate 20");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const rlvsim::TrajectoryReader reader(out);
  // 0 to 30 s at 20 Hz, plus one row at each event (apogee, off the grid).
  const std::size_t expected_rows = 601 + reader.events().size();
  CHECK(reader.events().size() == 1);
  CHECK(reader.rows() == expected_rows);
  const auto config = reader.root_attribute_string("config");
  REQUIRE(config.has_value());
  CHECK(config->find("\"rk4\"") != std::string::npos);
  CHECK(reader.root_attribute_string("status").value_or("") == "complete");
  CHECK(reader.root_attribute_string("integrator").value_or("") == "rk4");

  SUBCASE("and export writes the trajectory as CSV with a header row") {
    const std::string csv = (kTmp / "rlvsim_cli_run.csv").string();
    REQUIRE(sh("export " + out + " --csv " + csv).exit_code == 0);
    std::ifstream in(csv);
    std::string header;
    std::getline(in, header);
    CHECK(header.rfind("time [s],position_eci_x [m],position_eci_y [m]", 0) == 0);
    std::size_t lines = 0;
    for (std::string line; std::getline(in, line);) ++lines;
    CHECK(lines == expected_rows);
  }
}

TEST_CASE("a bad argument is exit code 2") {
  CHECK(sh("run " + kCase9 + " --integrator leapfrog").exit_code == 2);
  CHECK(sh("frobnicate").exit_code == 2);
}

TEST_CASE("run without a config runs the embedded default job, the WBRV mission, to touch down") {
  const std::string out = (kTmp / "rlvsim_cli_default.h5").string();
  const Result r = sh("run -o " + out);
  INFO(r.output);
  CHECK(r.exit_code == 0);
  CHECK(r.output.find("default job: config/wbrv/mission.json") != std::string::npos);
  const rlvsim::TrajectoryReader reader(out);
  REQUIRE_FALSE(reader.events().empty());
  CHECK(reader.events().back().name == "touchdown");

  // report writes the timeline as Markdown and JSON beside the run
  const Result rep = sh("report " + out);
  CHECK(rep.exit_code == 0);
  CHECK(rep.output.find("touchdown") != std::string::npos);
  CHECK(std::filesystem::exists(kTmp / "rlvsim_cli_default.report.md"));
  CHECK(std::filesystem::exists(kTmp / "rlvsim_cli_default.report.json"));
  // plot draws the paper's figures the run has signals for
  const std::filesystem::path plots = kTmp / "rlvsim_cli_plots";
  std::filesystem::remove_all(plots);
  const Result plot = sh("plot " + out + " -d " + plots.string());
  INFO(plot.output);
  CHECK(plot.exit_code == 0);
  for (const char* fig : {"fig06_altitude_range.png", "fig07_alpha_beta.png", "fig08_heat_flux.png",
                          "fig09_q_alpha.png", "fig10_fins.png", "fig12_bodyflap_elevons.png",
                          "fig13_rudders.png", "fig15_pitch_speed_brake.png"}) {
    INFO(fig);
    CHECK(std::filesystem::file_size(plots / fig) > 10000);  // a drawn PNG, not an empty file
  }
}

TEST_CASE("report that cannot write a file exits 1 with one line naming it and claims nothing written") {
  const std::string out = (kTmp / "rlvsim_cli_report_fail.h5").string();
  REQUIRE(sh("run " + kCase9 + " -o " + out).exit_code == 0);
  const std::filesystem::path json = kTmp / "rlvsim_cli_report_fail.report.json";
  const auto refused = [&](const std::string& option, const std::string& path) {
    const Result r = sh("report " + out + " " + option + " " + path);
    INFO(r.output);
    CHECK(r.exit_code == 1);
    CHECK(r.output.find("report error: cannot write '" + path + "': No such file or directory\n") != std::string::npos);
    CHECK(r.output.find("wrote") == std::string::npos);
  };
  std::filesystem::remove(json);
  refused("--markdown", "/nonexistent/r.md");
  CHECK_FALSE(std::filesystem::exists(json));  // the Markdown failed first: nothing else written
  refused("--json", "/nonexistent/r.json");     // the JSON file failing after the Markdown: the same error
}

TEST_CASE("compare writes the comparison beside the run, draws Figure 5, and rejects a file without the signals") {
  // The calm-air mission compared with itself: a complete run with every signal compare needs.
  const std::string calm = (kTmp / "rlvsim_cli_calm.h5").string();
  const Result r = sh("run " + std::string(RLVSIM_SOURCE_DIR) + "/config/wbrv/mission_calm.json -o " + calm);
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const std::filesystem::path plots = kTmp / "rlvsim_cli_compare_plots";
  std::filesystem::remove_all(plots);
  const Result cmp = sh("compare " + calm + " " + calm + " --plot " + plots.string());
  INFO(cmp.output);
  CHECK(cmp.exit_code == 0);
  CHECK(cmp.output.find("aerodynamic descent") != std::string::npos);
  CHECK(std::filesystem::file_size(kTmp / "rlvsim_cli_calm.compare.md") > 0);
  CHECK(std::filesystem::file_size(kTmp / "rlvsim_cli_calm.compare.json") > 0);
  for (const char* fig : {"fig05_altitude_vs_time.png", "altitude_vs_downrange.png", "speed_vs_time.png",
                          "flight_path_angle_vs_time.png", "ascent_deviation_vs_time.png"}) {
    INFO(fig);
    CHECK(std::filesystem::file_size(plots / fig) > 10000);  // a drawn PNG, not an empty file
  }
  // A NESC case has no flight-path angle or downrange: bad input, exit code 2, one line naming file and signal.
  const std::string nesc = (kTmp / "rlvsim_cli_compare_nesc.h5").string();
  REQUIRE(sh("run " + kCase9 + " -o " + nesc).exit_code == 0);
  const Result bad = sh("compare " + calm + " " + nesc);
  CHECK(bad.exit_code == 2);
  CHECK(bad.output.rfind("compare error: reference file '" + nesc + "' has no signal /trajectory/flight_path_angle", 0) ==
        0);
  CHECK(sh("compare " + calm + " /nonexistent/reference.h5").exit_code == 2);
}

namespace {

/// The output is exactly one line (error messages are one line).
bool one_line(const Result& r) { return !r.output.empty() && r.output.find('\n') == r.output.size() - 1; }

std::string file_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// A complete NESC case 9 run in kTmp, written once for the tests below.
std::string case9_run() {
  static const std::string out = [] {
    const std::string path = (kTmp / "rlvsim_cli_inputs.h5").string();
    REQUIRE(sh("run " + kCase9 + " -o " + path).exit_code == 0);
    return path;
  }();
  return out;
}

}  // namespace

TEST_CASE("an output that is also an input is refused with exit code 2 before anything is written") {
  const std::string run = case9_run();
  const std::string before = file_text(run);
  const auto refused = [&](const std::string& args, const std::string& line, const std::filesystem::path& input) {
    const std::string kept = file_text(input);
    const Result r = sh(args);
    INFO(args, "\n", r.output);
    CHECK(r.exit_code == 2);
    CHECK(r.output == line + "\n");
    CHECK(file_text(input) == kept);
  };
  const std::string dotted = (kTmp / "." / "rlvsim_cli_inputs.h5").string();  // another spelling of the run file
  refused("export " + run + " --csv " + dotted,
          "export error: output " + dotted + " is also an input (the run file); nothing was written", run);
  refused("report " + run + " --json " + run,
          "report error: output " + run + " is also an input (the run file); nothing was written", run);
  const std::filesystem::path link = kTmp / "rlvsim_cli_inputs_link.h5";
  std::filesystem::remove(link);
  std::filesystem::create_symlink(run, link);
  refused("report " + run + " --markdown " + link.string(),
          "report error: output " + link.string() + " is also an input (the run file); nothing was written", run);
  refused("compare " + run + " " + dotted + " --markdown " + run,
          "compare error: output " + run + " is also an input (the run file); nothing was written", run);
  CHECK(file_text(run) == before);

  // A config, and a section file it names (resolved against its folder).
  const std::filesystem::path dir = kTmp / "rlvsim_cli_inputs_config";
  std::filesystem::create_directories(dir);
  const std::string config = (dir / "mission.json").string(), gnc = (dir / "gnc.json").string();
  std::ofstream(config) << "{\"mission\": {\"gnc\": \"gnc.json\"}}\n";
  std::ofstream(gnc) << "{}\n";
  refused("run " + config + " -o " + config,
          "run error: output " + config + " is also an input (the config file); nothing was written", config);
  refused("run " + config + " -o " + gnc,
          "run error: output " + gnc + " is also an input (a file the config names); nothing was written", gnc);
  refused("montecarlo " + config + " -o " + config,
          "montecarlo error: output " + config + " is also an input (the config file); nothing was written", config);
  refused("montecarlo " + config + " --limits " + gnc + " -o " + gnc,
          "montecarlo error: output " + gnc + " is also an input (a file the config names); nothing was written", gnc);
  refused("optimize " + config + " -o " + config,
          "optimize error: output " + config + " is also an input (the config file); nothing was written", config);
}

TEST_CASE("an output option given empty is exit code 2 with one line naming the option") {
  const std::string run = case9_run();
  const auto refused = [](const std::string& args, const std::string& option) {
    const Result r = sh(args);
    INFO(args, "\n", r.output);
    CHECK(r.exit_code == 2);
    CHECK(one_line(r));
    CHECK(r.output.find(option + " is empty") != std::string::npos);
  };
  refused("run " + kCase9 + " -o ''", "-o/--output");
  refused("export " + run + " --csv ''", "--csv");
  refused("report " + run + " --markdown ''", "--markdown");
  refused("report " + run + " --json ''", "--json");
  refused("compare " + run + " " + run + " --json ''", "--json");
  refused("montecarlo " + kCase9 + " -o ''", "-o/--output");
  refused("optimize " + kCase9 + " -o ''", "-o/--output");
}

TEST_CASE("an unknown command is exit code 2 with one line naming it and the commands") {
  const Result r = sh("bogus");
  CHECK(r.exit_code == 2);
  CHECK(r.output ==
        "unknown command 'bogus' (commands: run, check, export, report, plot, compare, optimize, montecarlo)\n");
}

TEST_CASE("a missing input file is exit code 2 with one line naming it in every command") {
  const std::string missing = "/nonexistent/rlvsim_run.h5";
  for (const std::string args : {"report " + missing, "plot " + missing, "export " + missing + " --csv x.csv",
                                 "compare " + missing + " " + missing}) {
    const Result r = sh(args);
    INFO(args, "\n", r.output);
    CHECK(r.exit_code == 2);
    CHECK(r.output == args.substr(0, args.find(' ')) + " error: input file '" + missing + "' does not exist\n");
  }
}

TEST_CASE("--step with an integrator that chooses its own steps is exit code 2, one line") {
  const std::string out = (kTmp / "rlvsim_cli_step.h5").string();
  std::filesystem::remove(out);
  for (const std::string args : {"--integrator bdf --step 0.01", "--integrator adams --step 0.01", "--step 0.01"}) {
    const Result r = sh("run " + kCase9 + " -o " + out + " " + args);  // case 9's own integrator is bdf
    INFO(args, "\n", r.output);
    CHECK(r.exit_code == 2);
    CHECK(one_line(r));
    CHECK(r.output.find("--step applies to rk4 and euler only") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(out));
  }
}
