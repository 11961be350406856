#include "ingest.h"

#include "shadowbench/reports/benchmark_read.h"
#include "shadowbench/reports/report_read.h"
#include "shadowbench/service/api_json.h"
#include "shadowbench/vocabulary/diagnostics.h"

#include <algorithm>
#include <filesystem>
#include <set>

namespace sb::service {

Reply errorReply(int status, const std::string& message) { return {status, Json{{"error", message}}.dump()}; }

std::string artefactPath(const std::string& path) {
  if (path.empty() || path.find('\0') != std::string::npos || path.find('\\') != std::string::npos) return "";
  std::filesystem::path p(path);
  if (p.is_absolute() || p.has_root_name() || p.has_root_directory()) return "";
  std::filesystem::path n = p.lexically_normal();
  for (const auto& part : n)
    if (part == "..") return "";
  std::string out = n.generic_string();
  return out == "." || out.empty() || out.back() == '/' ? "" : out;
}

Reply ingest(store::Store& store, const Upload& upload) {
  ReadReport report;
  try {
    report = readReportText(upload.report, "report.json");
  } catch (const InputError& e) {
    return errorReply(400, e.what());
  }
  const RunInfo& run = report.run;
  if (run.end.empty() || run.exitCode < 0)
    return errorReply(400, "report.json: run.end: the run did not finish (a shard still running, or killed): upload it when it has");
  std::set<std::string> paths;
  for (const auto& [path, bytes] : upload.artefacts) {
    std::string p = artefactPath(path);
    if (p.empty()) return errorReply(400, "artefact \"" + path + "\": not a path inside the run folder");
    if (p == "report.json") return errorReply(400, "artefact \"" + path + "\": report.json is the report, not an artefact");
    if (!paths.insert(p).second) return errorReply(400, "artefact \"" + path + "\": given twice");
  }
  // ci/nightly --bench's benchmarks (bench/<binary>.json) become the run <run>-bench; read them all
  // first, so that a malformed one refuses the upload before anything is stored.
  std::vector<BenchmarkFile> bench;
  size_t benchmarks = 0;
  for (const auto& [path, bytes] : upload.artefacts) {
    std::filesystem::path p(artefactPath(path));
    if (p.parent_path() != "bench" || p.extension() != ".json") continue;
    try {
      bench.push_back(readBenchmarkText(bytes, p.generic_string(), p.stem().string()));
    } catch (const InputError& e) {
      return errorReply(400, e.what());
    }
    benchmarks += bench.back().scenario.passes.size();
  }
  std::sort(bench.begin(), bench.end(), [](const BenchmarkFile& a, const BenchmarkFile& b) { return a.scenario.name < b.scenario.name; });
  if (store.run(run.id)) return errorReply(409, "run " + run.id + " is already in the store: a run is stored once");
  try {
    store.beginRun(run, "uploaded");
    for (const ScenarioResult& r : report.scenarios) store.addScenario(run.id, r);
    store.addArtefact(run.id, "report.json", upload.report);
    for (const auto& [path, bytes] : upload.artefacts) store.addArtefact(run.id, artefactPath(path), bytes);
    store.finishRun(run);
    size_t fresh = 0;
    for (const store::Finding& f : store.analyseRun(run.id)) fresh += f.isNew;
    Json reply{{"run", run.id}, {"scenarios", report.scenarios.size()}, {"artefacts", upload.artefacts.size() + 1}};
    if (!bench.empty()) {
      std::vector<ScenarioResult> scenarios;
      for (const BenchmarkFile& f : bench) scenarios.push_back(f.scenario);
      const RunInfo benchRun = benchRunOf(run, bench);
      for (const store::Finding& f : store::recordRun(store, benchRun, "uploaded", scenarios)) fresh += f.isNew;
      reply["bench_run"] = benchRun.id;
      reply["benchmarks"] = benchmarks;
    }
    reply["new_findings"] = fresh;
    return {201, reply.dump()};
  } catch (const store::StoreError& e) {
    return errorReply(500, std::string(e.what()) + " (the run stays incomplete in the store)");
  }
}

}  // namespace sb::service
