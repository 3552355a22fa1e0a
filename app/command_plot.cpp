#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "app/commands.h"
#include "app/output_paths.h"
#include "io/campaign_file_writer.h"
#include "io/campaign_reader.h"
#include "rlvsim/campaign_plot_script.h"
#include "rlvsim/plot_script.h"

namespace rlvsim::app {

CLI::App* add_plot_command(CLI::App& app, PlotCommandOptions& o) {
  auto* plot = app.add_subcommand("plot", "PNG figures mirroring the paper's Figures 6-15 (python3-matplotlib)");
  plot->add_option("run", o.input, "HDF5 file written by rlvsim run (or a campaign of rlvsim montecarlo)")
      ->required();
  plot->add_option("-d,--dir", o.dir, "output folder")->capture_default_str();
  plot->add_option("--run", o.kept_run, "campaign file: plot the kept trajectory 'nominal' or INDEX as a run");
  return plot;
}

int run_plot_script(const char* script_text, const std::vector<std::string>& args) {
  const std::filesystem::path script =
      std::filesystem::temp_directory_path() / ("rlvsim_plot_" + std::to_string(getpid()) + ".py");
  std::ofstream(script) << script_text;
  const std::string python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const auto quote = [](const std::string& s) {
    std::string q = "'";
    for (char c : s) q += (c == '\'' ? std::string("'\\''") : std::string(1, c));
    return q + "'";
  };
  std::string command = python + " " + quote(script.string());
  for (const auto& a : args) command += " " + quote(a);
  const int status = std::system(command.c_str());
  std::filesystem::remove(script);
  if (status != 0) {
    std::cerr << "plot error: " << python << " failed (needs python3-matplotlib and python3-h5py)\n";
    return 1;
  }
  return 0;
}

int run_plot_command(const PlotCommandOptions& o) {
  if (refuse_missing_input("plot", o.input)) return 2;
  if (!is_campaign_file(o.input)) {
    if (!o.kept_run.empty()) {
      std::cerr << "plot error: --run needs a campaign file; " << o.input << " is not one\n";
      return 2;
    }
    return run_plot_script(kPlotScript, {o.input, o.dir});
  }
  if (o.kept_run.empty()) return run_plot_script(kCampaignPlotScript, {o.input, o.dir});
  // A kept trajectory of the campaign, copied out into a run file (io/campaign_file_writer.h).
  const std::filesystem::path tmp = std::filesystem::temp_directory_path() /
                                    ("rlvsim_kept_" + std::to_string(getpid()) + "_" + o.kept_run + ".h5");
  try {
    extract_kept_trajectory(o.input, o.kept_run, tmp.string());
  } catch (const std::exception& e) {
    std::cerr << "plot error: " << e.what() << '\n';
    return 1;
  }
  const int code = run_plot_script(kPlotScript, {tmp.string(), o.dir});
  std::filesystem::remove(tmp);
  return code;
}

}  // namespace rlvsim::app
