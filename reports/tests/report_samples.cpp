// Writes every report of the sample results into a folder (report.json, report.html, junit.xml,
// benchmark.json), for the checks that need the files themselves: the JUnit schema test.
#include "sample_results.h"

#include "shadowbench/reports/report_files.h"

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: report_samples OUT_DIR\n";
    return 2;
  }
  std::filesystem::create_directories(argv[1]);
  sb::ReportFilesSink sink(argv[1], sb::sampleRun());
  for (const sb::ScenarioResult& r : sb::sampleResults()) sink.scenarioDone(r);
  sb::RunInfo done = sb::sampleRun();
  done.end = "2026-12-13T17:00:00Z";
  sink.runFinish(done);
  return 0;
}
