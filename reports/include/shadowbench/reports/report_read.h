#pragma once
// Reading a run's report.json back (for `bless`, `merge` and, later, ingest): the run and every
// scenario as report.json holds it, so writing what was read gives the same report. A malformed
// file is an InputError naming the file and the field; nothing is half-read.
#include "shadowbench/harness/scenario_result.h"
#include "shadowbench/reports/report_json.h"

#include <filesystem>

namespace sb {

struct ReadReport {
  RunInfo run;
  std::vector<ScenarioResult> scenarios;
};

ReadReport readReport(const std::filesystem::path& file);
// The same from a report's text (an upload); `name` names it in errors.
ReadReport readReportText(const std::string& text, const std::string& name);
ReadReport readReportJson(const nlohmann::ordered_json& report, const std::string& name);

}  // namespace sb
