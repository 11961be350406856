#pragma once
// Every file of a run's report, rewritten after each scenario so a killed run leaves a valid,
// readable report of what finished: report.json, report.html, benchmark.json and junit.xml, each
// written atomically (a temporary file, then a rename), so a failed write leaves the previous file whole.
#include "shadowbench/harness/runner.h"
#include "shadowbench/reports/report_html.h"
#include "shadowbench/reports/report_json.h"

#include <filesystem>

namespace sb {

class ReportFilesSink : public ResultSink {
 public:
  ReportFilesSink(std::filesystem::path dir, RunInfo run, HtmlOptions html = {})
      : mDir(std::move(dir)), mRun(std::move(run)), mHtml(std::move(html)) {}
  void runBegin(const RunInfo& run) override;
  void scenarioDone(const ScenarioResult& r) override;
  // Records the end and exit code and writes every file once more.
  void runFinish(const RunInfo& run) override;
  const std::vector<ScenarioResult>& results() const { return mResults; }
  // Why the latest write failed; empty when the files hold every result so far. A failed write (a
  // full disk, a folder that cannot be written) does not stop the run: the files keep what the last
  // write that succeeded put there, and every later write tries again with all the results.
  const std::string& writeError() const { return mWriteError; }
  // A finished run's results all at once (`merge`): every file written once, not after each scenario.
  void writeFinished(const RunInfo& run, std::vector<ScenarioResult> results);

 private:
  void write();
  std::filesystem::path mDir;
  RunInfo mRun;
  HtmlOptions mHtml;
  std::vector<ScenarioResult> mResults;
  std::string mWriteError;
};

}  // namespace sb
