#include "shadowbench/reports/report_files.h"

#include "shadowbench/reports/benchmark_json.h"
#include "shadowbench/reports/junit.h"

#include <chrono>

namespace sb {

void ReportFilesSink::scenarioDone(const ScenarioResult& r) {
  mResults.push_back(r);
  write();
}

void ReportFilesSink::runBegin(const RunInfo& run) {
  double spent = mRun.reportSeconds;
  mRun = run;
  mRun.reportSeconds = spent;
}

void ReportFilesSink::runFinish(const RunInfo& run) {
  runBegin(run);
  write();
}

void ReportFilesSink::writeFinished(const RunInfo& run, std::vector<ScenarioResult> results) {
  mResults = std::move(results);
  runFinish(run);
}

void ReportFilesSink::write() {
  auto start = std::chrono::steady_clock::now();
  // report.json first: it is the record; the others are views of it.
  writeFileAtomically(mDir / "report.json", reportJson(mRun, mResults).dump(2) + "\n");
  writeFileAtomically(mDir / "report.html", reportHtml(mRun, mResults, mHtml));
  writeFileAtomically(mDir / "benchmark.json", benchmarkJson(mRun, mResults).dump(2) + "\n");
  writeFileAtomically(mDir / "junit.xml", junitXml(mResults));
  mRun.reportSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace sb
