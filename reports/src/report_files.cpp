#include "shadowbench/reports/report_files.h"

#include "shadowbench/reports/benchmark_json.h"
#include "shadowbench/reports/junit.h"

#include <chrono>
#include <functional>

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
  mWriteError.clear();
  // Each file is tried even when one before it failed: a CI that reads only junit.xml gets the
  // newest one that could be written.
  auto attempt = [&](const char* name, const std::function<std::string()>& text) {
    const std::string body = text();
    try {
      writeFileAtomically(mDir / name, body);
    } catch (const std::exception& e) {
      if (mWriteError.empty()) mWriteError = e.what();
    }
  };
  // report.json first: it is the record; the others are views of it.
  attempt("report.json", [&] { return reportJson(mRun, mResults).dump(2) + "\n"; });
  attempt("report.html", [&] { return reportHtml(mRun, mResults, mHtml); });
  attempt("benchmark.json", [&] { return benchmarkJson(mRun, mResults).dump(2) + "\n"; });
  attempt("junit.xml", [&] { return junitXml(mResults); });
  mRun.reportSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace sb
