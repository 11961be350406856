#pragma once
// report.json: the run and its scenarios, as reports/schema/report.schema.json describes. Paths in
// it are relative to the report's folder. ReportFilesSink (report_files.h) writes it atomically
// after every scenario, so a killed run leaves a valid report of what finished. RunInfo is the
// harness's (run_info.h).
#include "shadowbench/harness/runner.h"
#include "shadowbench/vocabulary/files.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace sb {

constexpr int kReportSchemaVersion = 1;

nlohmann::ordered_json scenarioJson(const ScenarioResult& r);
// The run's identity as report.json's `run` holds it (id, group, suites, commit, host, device, ...):
// also the service's run objects (docs/api.yaml), which add what the store knows of the run.
nlohmann::ordered_json runIdentityJson(const RunInfo& run);
nlohmann::ordered_json reportJson(const RunInfo& run, const std::vector<ScenarioResult>& results);

}  // namespace sb
