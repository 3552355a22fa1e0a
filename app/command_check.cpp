#include <iostream>

#include "app/commands.h"
#include "io/config_reader.h"
#include "sim/run/signal_selection.h"

namespace rlvsim::app {

CLI::App* add_check_command(CLI::App& app, std::string& config_path) {
  auto* check = app.add_subcommand("check", "validate a config and its data files without running");
  check->add_option("config", config_path, "JSON config file")->required();
  return check;
}

int run_check_command(const std::string& config_path) {
  try {
    const SimConfig config = load_config_file(config_path);
    const auto system = make_system(config);        // reads and checks the data files too
    select_signals(*system, config.output_signals);  // /output/signals names
    std::cout << config_path << ": ok (" << config.name << ", " << system->size() << " states, "
              << to_string(config.solver.kind) << ")\n";
    return 0;
  } catch (const ConfigError& e) {
    std::cerr << e.what() << '\n';
  } catch (const std::exception& e) {
    std::cerr << "config error: " << e.what() << '\n';
  }
  return 2;
}

}  // namespace rlvsim::app
