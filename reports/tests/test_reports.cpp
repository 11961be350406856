// report.json against a golden file, and junit.xml's structure. To regenerate the golden file after
// an intended change: SHADOWBENCH_UPDATE_GOLDEN=1 build/reports/tests/reports_tests (or your build folder's), then review the diff.
#include "sample_results.h"

#include "shadowbench/reports/junit.h"
#include "shadowbench/reports/report_files.h"
#include "shadowbench/reports/report_json.h"

#include "file_size_limit.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

namespace sb {
namespace {

namespace fs = std::filesystem;

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(ReportJson, MatchesTheGoldenFile) {
  std::string text = reportJson(sampleRun(), sampleResults()).dump(2) + "\n";
  fs::path golden = fs::path(REPORTS_TEST_DATA) / "golden_report.json";
  if (std::getenv("SHADOWBENCH_UPDATE_GOLDEN")) writeFileAtomically(golden, text);
  EXPECT_EQ(text, readFile(golden)) << "report.json changed; if intended, regenerate (see the comment at the top)";
}

TEST(ReportJson, SummaryCountsAndExitCode) {
  auto j = reportJson(sampleRun(), sampleResults());
  EXPECT_EQ(j["summary"]["pass"], 1);
  EXPECT_EQ(j["summary"]["fail"], 1);
  EXPECT_EQ(j["summary"]["error"], 1);
  EXPECT_EQ(j["exit_code"], 1);
  EXPECT_TRUE(j["scenarios"][0]["metrics"]["psnr/visibility/lit/light0"].is_null());
  EXPECT_EQ(j["scenarios"][0]["notes"]["psnr/visibility/lit/light0"], "the images are identical in this region: PSNR is infinite");
  EXPECT_EQ(j["scenarios"][0]["passes"]["shadows"]["median_ms"], 1.5);
  EXPECT_FALSE(j["scenarios"][0].contains("error"));
  EXPECT_TRUE(j["scenarios"][2].contains("error"));
}

TEST(ReportFiles, EveryFileIsRewrittenAfterEveryScenario) {
  fs::path dir = fs::temp_directory_path() / ("sb-report-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  ReportFilesSink sink(dir, sampleRun());
  auto results = sampleResults();
  sink.scenarioDone(results[0]);
  // A run killed now leaves every file, each describing the one finished scenario.
  auto first = nlohmann::json::parse(readFile(dir / "report.json"));
  EXPECT_EQ(first["scenarios"].size(), 1u);
  EXPECT_NE(readFile(dir / "report.html").find("id=\"s-smoke-jitter-flicker\""), std::string::npos);
  EXPECT_NE(readFile(dir / "junit.xml").find("tests=\"3\""), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(readFile(dir / "benchmark.json"))["benchmarks"].size(), 6u);  // 3 frames, 3 aggregates
  sink.scenarioDone(results[1]);
  RunInfo done = sampleRun();
  done.end = "2026-12-13T17:00:00Z";
  sink.runFinish(done);
  auto last = nlohmann::json::parse(readFile(dir / "report.json"));
  EXPECT_EQ(last["scenarios"].size(), 2u);
  EXPECT_EQ(last["run"]["end"], "2026-12-13T17:00:00Z");
  EXPECT_NE(readFile(dir / "report.html").find("id=\"s-smoke-weak-control\""), std::string::npos);
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
  fs::remove_all(dir);
}

// A full disk after the first scenario: the write fails without stopping the run (the sink keeps
// the error for the command to report), every file still holds the first scenario whole, no
// temporary is left, and the next write that succeeds holds every result, the one whose write
// failed included.
TEST(ReportFiles, AFailedWriteKeepsTheLastWholeReportAndTheNextWriteCatchesUp) {
  fs::path dir = fs::temp_directory_path() / ("sb-report-full-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  ReportFilesSink sink(dir, sampleRun());
  auto results = sampleResults();
  sink.scenarioDone(results[0]);
  EXPECT_EQ(sink.writeError(), "");
  std::map<std::string, std::string> before;
  for (const char* f : {"report.json", "report.html", "benchmark.json", "junit.xml"}) before[f] = readFile(dir / f);
  {
    const test::FileSizeLimit full(1);
    EXPECT_NO_THROW(sink.scenarioDone(results[1]));
  }
  EXPECT_NE(sink.writeError().find((dir / "report.json").string()), std::string::npos) << sink.writeError();
  EXPECT_NE(sink.writeError().find("File too large"), std::string::npos) << sink.writeError();
  for (const auto& [f, text] : before) EXPECT_EQ(readFile(dir / f), text) << f << " is not the last whole one";
  EXPECT_EQ(nlohmann::json::parse(readFile(dir / "report.json"))["scenarios"].size(), 1u);
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
  sink.scenarioDone(results[2]);
  EXPECT_EQ(sink.writeError(), "");
  EXPECT_EQ(nlohmann::json::parse(readFile(dir / "report.json"))["scenarios"].size(), 3u);
  fs::remove_all(dir);
}

TEST(Junit, OneCasePerScenarioGateAndControlWithFailuresExplained) {
  std::string xml = junitXml(sampleResults());
  EXPECT_NE(xml.find("<testsuites name=\"shadowbench\" tests=\"7\" failures=\"2\" errors=\"1\" time=\"5.000\">"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<testcase classname=\"smoke.jitter-flicker\" name=\"gate flicker\""), std::string::npos);
  EXPECT_NE(xml.find("control jittered-depth passed its gates: the gate lost its power"), std::string::npos);
  EXPECT_NE(xml.find("&lt;file&gt; &amp; &quot;quotes&quot;"), std::string::npos);  // escaped
  EXPECT_EQ(xml.find("<file>"), std::string::npos);
}

}  // namespace
}  // namespace sb

#include "shadowbench/reports/report_read.h"
#include "shadowbench/vocabulary/diagnostics.h"

namespace sb {
namespace {

TEST(ReportRead, WritingWhatWasReadGivesTheSameReport) {
  auto text = [](const ReadReport& r) { return reportJson(r.run, r.scenarios).dump(2); };
  ReadReport r = readReport(std::filesystem::path(REPORTS_TEST_DATA) / "golden_report.json");
  RunInfo run = sampleRun();
  EXPECT_EQ(text(r), reportJson(run, sampleResults()).dump(2));
}

TEST(ReportRead, ReadsBackWhatWasWritten) {
  ReadReport r = readReport(std::filesystem::path(REPORTS_TEST_DATA) / "golden_report.json");
  ASSERT_EQ(r.scenarios.size(), 3u);
  EXPECT_EQ(r.run.id, "20261213-165500-ab12");
  EXPECT_EQ(r.run.commit, "0123abcd");
  const ScenarioResult& s = r.scenarios[0];
  EXPECT_EQ(s.suiteFile, "suites/smoke.json");
  EXPECT_EQ(s.status, Status::Pass);
  EXPECT_EQ(*s.metrics.at("rmse/visibility/all/light0").value, 0.0125);
  EXPECT_FALSE(s.metrics.at("psnr/visibility/lit/light0").value);
  EXPECT_EQ(s.passes.at("shadows").samplesMs, (std::vector<double>{1.4, 1.5, 1.6}));
  EXPECT_EQ(s.metricSpread.at("rmse/visibility/all/light0"), 0.0011);
  EXPECT_EQ(r.scenarios[2].status, Status::Error);
}

TEST(ReportRead, CorruptReportNamesFileAndField) {
  std::filesystem::path dir = std::filesystem::temp_directory_path() / ("sb-read-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  auto j = nlohmann::json::parse(readFile(std::filesystem::path(REPORTS_TEST_DATA) / "golden_report.json"));
  j["scenarios"][1]["passes"]["shadows"]["samples_ms"] = "fast";
  writeFileAtomically(dir / "report.json", j.dump());
  try {
    readReport(dir / "report.json");
    FAIL() << "read a corrupt report";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics().items()[0].path, "scenarios[1].passes.shadows.samples_ms");
    EXPECT_NE(e.diagnostics().items()[0].file.find("report.json"), std::string::npos);
  }
  writeFileAtomically(dir / "report.json", "{\"schema_version\": 1, \"run\": ");
  EXPECT_THROW(readReport(dir / "report.json"), InputError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sb
