#include <iostream>

#include "app/commands.h"
#include "app/output_paths.h"
#include "app/report_files.h"
#include "io/campaign_reader.h"
#include "io/campaign_report.h"
#include "io/run_report.h"

namespace rlvsim::app {

CLI::App* add_report_command(CLI::App& app, ReportCommandOptions& o) {
  auto* rep = app.add_subcommand(
      "report", "event timeline and extrema of a run, or statistics of a campaign (screen, Markdown, JSON)");
  rep->add_option("run", o.input, "HDF5 file written by rlvsim run")->required();
  rep->add_option("--markdown", o.markdown, "Markdown file (default: RUN.report.md)");
  rep->add_option("--json", o.json, "JSON file (default: RUN.report.json)");
  return rep;
}

int run_report_command(const ReportCommandOptions& o) {
  if (refuse_missing_input("report", o.input) || (o.markdown && refuse_empty_output("report", "--markdown", *o.markdown)) ||
      (o.json && refuse_empty_output("report", "--json", *o.json))) {
    return 2;
  }
  const std::string md = o.markdown ? *o.markdown : report_path_beside(o.input, ".report.md");
  const std::string json = o.json ? *o.json : report_path_beside(o.input, ".report.json");
  const std::vector<CommandInput> inputs{{o.input, "the run file"}};
  if (refuse_output_over_input("report", md, inputs) || refuse_output_over_input("report", json, inputs)) return 2;
  try {
    if (is_campaign_file(o.input)) {
      // A Monte Carlo campaign (rlvsim_file_format "rlvsim campaign v1"): io/campaign_report.h.
      const CampaignReport report = build_campaign_report(o.input);
      std::cout << format_campaign_report_text(report);
      write_report_files(md, format_campaign_report_markdown(report), json, campaign_report_to_json(report));
    } else {
      const RunReport report = build_run_report(o.input);
      std::cout << format_report_text(report);
      write_report_files(md, format_report_markdown(report), json, report_to_json(report));
    }
  } catch (const std::exception& e) {
    std::cerr << "report error: " << e.what() << '\n';
    return 1;
  }
  std::cout << "\nwrote " << md << " and " << json << '\n';
  return 0;
}

}  // namespace rlvsim::app
