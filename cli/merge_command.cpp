// `shadowbench merge RUN_DIR... --out DIR`: the shards of one run group joined into one run folder
// (report.json, report.html, junit.xml, benchmark.json and the images), as if one run had made it.
#include "commands.h"
#include "suite_input.h"

#include "shadowbench/harness/runner.h"
#include "shadowbench/reports/report_files.h"
#include "shadowbench/reports/report_read.h"
#include "shadowbench/scene/suite_parser.h"
#include "shadowbench/vocabulary/diagnostics.h"

#include <algorithm>
#include <iostream>
#include <map>
#include <memory>
#include <set>

namespace sb::cli {

namespace {

namespace fs = std::filesystem;

struct MergeOptions {
  std::vector<std::string> runDirs;
  std::string out;
};

struct Shard {
  std::string dir;
  ReadReport report;
};

// Scenario order as the suites list them, so the merged report reads like an unsharded one; a suite
// that cannot be read now leaves its scenarios in the order the shards gave them.
std::map<std::string, size_t> suiteOrder(const std::vector<std::string>& suiteFiles) {
  std::map<std::string, size_t> order;
  size_t next = 0;
  for (const std::string& f : suiteFiles) {
    Diagnostics d;
    Suite s = parseSuiteFile(f, d);
    for (const Scenario& sc : s.scenarios) order.emplace(s.name + "/" + sc.name, next++);
  }
  return order;
}

std::string joinDistinct(const std::vector<std::string>& values) {
  std::vector<std::string> seen;
  for (const std::string& v : values)
    if (std::find(seen.begin(), seen.end(), v) == seen.end()) seen.push_back(v);
  std::string out;
  for (const std::string& v : seen) out += (out.empty() ? "" : ", ") + v;
  return out;
}

int runMerge(const MergeOptions& o) {
  std::vector<Shard> shards;
  try {
    for (const std::string& dir : o.runDirs) shards.push_back({dir, readReport(fs::path(dir) / "report.json")});
  } catch (const InputError& e) {
    printDiagnostics(e.diagnostics());
    return kExitBadInput;
  }
  const RunInfo& first = shards.front().report.run;
  std::map<std::string, std::string> holder;  // suite/scenario -> the shard folder that ran it
  std::vector<std::pair<ScenarioResult, std::string>> all;
  for (const Shard& s : shards) {
    const RunInfo& r = s.report.run;
    if (r.group != first.group || r.suiteHash != first.suiteHash || r.suites != first.suites) {
      std::cerr << "error: " << s.dir << "/report.json: run.group: run group \"" << r.group << "\" (suites " << r.suiteHash.substr(0, 12)
                << ") is not the run group of " << shards.front().dir << " (\"" << first.group << "\", suites "
                << first.suiteHash.substr(0, 12) << "): only the shards of one run merge\n";
      return kExitBadInput;
    }
    if (r.end.empty()) {
      std::cerr << "error: " << s.dir << "/report.json: run.end: the shard did not finish (killed or still running)\n";
      return kExitBadInput;
    }
    for (const ScenarioResult& sc : s.report.scenarios) {
      std::string key = sc.suite + "/" + sc.name;
      if (auto [it, fresh] = holder.emplace(key, s.dir); !fresh) {
        std::cerr << "error: " << s.dir << "/report.json: scenarios: " << key << " is also in " << it->second
                  << ": shards of one run hold disjoint scenarios\n";
        return kExitBadInput;
      }
      all.emplace_back(sc, s.dir);
    }
  }
  std::map<std::string, size_t> order = suiteOrder(first.suites);
  std::stable_sort(all.begin(), all.end(), [&](const auto& a, const auto& b) {
    auto rank = [&](const ScenarioResult& r) {
      auto it = order.find(r.suite + "/" + r.name);
      return it == order.end() ? order.size() : it->second;
    };
    return rank(a.first) < rank(b.first);
  });

  fs::path out(o.out);
  fs::create_directories(out);
  // Each scenario's images sit under its own <suite>/<scenario>/ folder of its shard, so copying them
  // keeps every relative path in the report valid and no two shards write the same file.
  for (const auto& [sc, dir] : all) {
    for (const auto& [role, rel] : sc.images) {
      fs::path from = fs::path(dir) / rel, to = out / rel;
      std::error_code ec;
      fs::create_directories(to.parent_path(), ec);
      fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
      if (ec) std::cerr << "warning: " << from.string() << ": not copied (" << ec.message() << "); the report shows it missing\n";
    }
  }

  RunInfo run = first;
  std::vector<std::string> hosts, cpus, ids;
  for (const Shard& s : shards) {
    run.start = std::min(run.start, s.report.run.start);
    run.end = std::max(run.end, s.report.run.end);
    hosts.push_back(s.report.run.host);
    cpus.push_back(s.report.run.cpuModel);
    ids.push_back(s.report.run.id);
  }
  run.id = "merge-" + first.group;
  run.host = joinDistinct(hosts);
  run.cpuModel = joinDistinct(cpus);
  run.shard = "1/1";
  run.reportSeconds = 0.0;
  std::vector<ScenarioResult> results;
  for (auto& [sc, dir] : all) results.push_back(std::move(sc));
  run.exitCode = exitCodeFor(results);
  const size_t merged = results.size();
  ReportFilesSink report(out, run, HtmlOptions{o.out, "shadowbench", ""});
  report.writeFinished(run, std::move(results));
  if (!report.writeError().empty()) {
    std::cerr << "error: the merged report files could not be written: " << report.writeError() << "\n";
    return kExitScenarioError;
  }
  std::cout << "merged " << merged << " scenarios from " << shards.size() << " shards (" << joinDistinct(ids) << ") into "
            << (out / "report.html").string() << "\n";
  return run.exitCode;
}

}  // namespace

Command addMergeCommand(CLI::App& app) {
  auto o = std::make_shared<MergeOptions>();
  CLI::App* sub = app.add_subcommand("merge", "Join the shards of one run group into one run folder; exits with the merged run's code");
  sub->add_option("run_dirs", o->runDirs, "The shards' run folders")->required();
  sub->add_option("--out", o->out, "The merged run folder")->required();
  return {sub, [o] { return runMerge(*o); }};
}

}  // namespace sb::cli
