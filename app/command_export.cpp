#include <iostream>

#include "app/commands.h"
#include "app/output_paths.h"
#include "io/csv_export.h"

namespace rlvsim::app {

CLI::App* add_export_command(CLI::App& app, ExportCommandOptions& o) {
  auto* exp = app.add_subcommand("export", "export /trajectory of a run to CSV");
  exp->add_option("run", o.input, "HDF5 file written by rlvsim run")->required();
  exp->add_option("--csv", o.csv, "CSV file to write")->required();
  return exp;
}

int run_export_command(const ExportCommandOptions& o) {
  if (refuse_missing_input("export", o.input) || refuse_empty_output("export", "--csv", o.csv)) return 2;
  const std::vector<CommandInput> inputs{{o.input, "the run file"}};
  if (refuse_output_over_input("export", o.csv, inputs)) return 2;
  try {
    export_trajectory_csv(o.input, o.csv);
    std::cout << "wrote " << o.csv << '\n';
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "export error: " << e.what() << '\n';
    return 1;
  }
}

}  // namespace rlvsim::app
