#pragma once
// report.json: the run and its scenarios, as reports/schema/report.schema.json describes. Paths in
// it are relative to the report's folder. ReportFilesSink (report_files.h) writes it atomically
// after every scenario, so a killed run leaves a valid report of what finished.
#include "shadowbench/harness/runner.h"
#include "shadowbench/vocabulary/files.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace sb {

constexpr int kReportSchemaVersion = 1;

struct RunInfo {
  std::string id;
  std::vector<std::string> suites;
  std::string start;  // ISO 8601, UTC
  std::string end;    // empty while the run goes on
  std::string commit; // empty when unknown
  std::string host;
  EngineDevice device;
  double reportSeconds = 0.0;  // spent writing the report files so far (all writes before this one)
};

nlohmann::ordered_json scenarioJson(const ScenarioResult& r);
nlohmann::ordered_json reportJson(const RunInfo& run, const std::vector<ScenarioResult>& results);

// Writes `text` to `file` through a temporary file in the same folder and a rename.

std::string utcNow();  // ISO 8601 with seconds, e.g. 2026-12-13T16:55:14Z

}  // namespace sb
