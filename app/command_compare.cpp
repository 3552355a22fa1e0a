#include <filesystem>
#include <iostream>

#include "app/commands.h"
#include "app/output_paths.h"
#include "app/report_files.h"
#include "io/hdf5_reader.h"
#include "rlvsim/compare_plot_script.h"
#include "sim/reference/trajectory_comparison.h"

namespace rlvsim::app {

CLI::App* add_compare_command(CLI::App& app, CompareCommandOptions& o) {
  auto* cmp = app.add_subcommand("compare", "deviations of a run from a reference trajectory (screen, Markdown, JSON)");
  cmp->add_option("run", o.run, "HDF5 file written by rlvsim run (e.g. the 6-DOF mission)")->required();
  cmp->add_option("reference", o.reference, "HDF5 reference trajectory (e.g. the point-mass run)")->required();
  cmp->add_option("--markdown", o.markdown, "Markdown file (default: RUN.compare.md)");
  cmp->add_option("--json", o.json, "JSON file (default: RUN.compare.json)");
  cmp->add_option("--plot", o.plot_dir, "also draw PNGs (Figure 5 and others) into this folder");
  return cmp;
}

int run_compare_command(const CompareCommandOptions& o) {
  if (refuse_missing_input("compare", o.run) || refuse_missing_input("compare", o.reference) ||
      (o.markdown && refuse_empty_output("compare", "--markdown", *o.markdown)) ||
      (o.json && refuse_empty_output("compare", "--json", *o.json))) {
    return 2;
  }
  const std::string md =
      o.markdown ? *o.markdown : std::filesystem::path(o.run).replace_extension(".compare.md").string();
  const std::string json =
      o.json ? *o.json : std::filesystem::path(o.run).replace_extension(".compare.json").string();
  const std::vector<CommandInput> inputs{{o.run, "the run file"}, {o.reference, "the reference file"}};
  if (refuse_output_over_input("compare", md, inputs) || refuse_output_over_input("compare", json, inputs)) return 2;
  TrajectoryComparison c;
  try {
    c = compare_trajectories(TrajectoryReader(o.run), TrajectoryReader(o.reference));
  } catch (const std::exception& e) {
    std::cerr << "compare error: " << e.what() << '\n';
    return 2;
  }
  std::cout << format_comparison_text(c);
  try {
    write_report_files(md, format_comparison_markdown(c), json, comparison_to_json(c));
  } catch (const std::exception& e) {
    std::cerr << "compare error: " << e.what() << '\n';
    return 1;
  }
  std::cout << "\nwrote " << md << " and " << json << '\n';
  return o.plot_dir.empty() ? 0 : run_plot_script(kComparePlotScript, {o.run, o.reference, o.plot_dir});
}

}  // namespace rlvsim::app
