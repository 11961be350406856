#include "shadowbench/reports/report_html.h"

#include "html_text.h"
#include "report_html_sections.h"
#include "templates.h"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace sb {

using html::badge;
using html::esc;
using html::num;

namespace {

// Failures first, as Blender's render reports do: what needs a person comes before what passed.
int severity(Status s) {
  switch (s) {
    case Status::Fail: return 0;
    case Status::Error: return 1;
    case Status::Inconclusive: return 2;
    case Status::Pass: return 3;
  }
  return 4;
}

std::string header(const RunInfo& run, const std::vector<ScenarioResult>& results) {
  std::map<Status, int> counts;
  for (const ScenarioResult& r : results) ++counts[r.status];
  std::string suites;
  for (const std::string& s : run.suites) suites += (suites.empty() ? "" : ", ") + esc(s);
  std::string s = "<div class=\"inner\"><div><h1>shadowbench report</h1><div class=\"meta\">";
  s += "run <b>" + esc(run.id) + "</b> · suites <b>" + suites + "</b><br>";
  s += "started <b>" + esc(run.start) + "</b> · " + (run.end.empty() ? "<b>still running</b> (this page is rewritten after every scenario)" : "ended <b>" + esc(run.end) + "</b>");
  if (run.interruptedBy != 0)
    s += " · <b class=\"interrupted\">interrupted by " + std::string(interruptSignalName(run.interruptedBy)) +
         "</b>: the scenarios below finished, the rest did not run";
  s += " · commit <b>" + (run.commit.empty() ? std::string("unknown") : esc(run.commit.substr(0, 12))) + "</b> · host <b>" + esc(run.host) + "</b><br>";
  s += "device <b>" + esc(run.device.name) + "</b> · driver <b>" + esc(run.device.driver) + " " + esc(run.device.driverVersion) + "</b>";
  if (!run.device.mesaVersion.empty()) s += " · Mesa <b>" + esc(run.device.mesaVersion) + "</b>";
  s += " · exit code <b>" + std::to_string(runExitCode(run, results)) + "</b></div></div><div class=\"counts\">";
  for (Status st : {Status::Fail, Status::Error, Status::Inconclusive, Status::Pass})
    s += std::string("<div class=\"count ") + toString(st) + "\"><b>" + std::to_string(counts[st]) + "</b>" + toString(st) + "</div>";
  return s + "</div></div>";
}

std::string failingGates(const ScenarioResult& r) {
  if (r.status == Status::Error) return "<div class=\"error-box\">" + esc(r.error) + "</div>";
  std::string s;
  for (const GateResult& g : r.gates) {
    if (g.verdict == Verdict::Pass) continue;
    std::string test = g.comparison == "baseline" ? "vs baseline (tolerance " + num(g.threshold) + ")" : esc(g.comparison) + " " + num(g.threshold);
    s += "<div class=\"gate-line\">" + badge(html::verdictClass(g.verdict), toString(g.verdict)) + " <b>" + esc(g.name) + "</b>: <span class=\"mono\">" +
         html::value(g.value) + ", needs " + test + "</span></div>";
  }
  return s.empty() ? "<span class=\"note\">none</span>" : s;
}

std::string controlsCell(const ScenarioResult& r) {
  std::string s;
  for (const ControlResult& c : r.controls) {
    auto [cls, words] = html::controlBadge(c);
    s += "<div class=\"gate-line\">" + esc(c.name) + " " + badge(cls, words) + "</div>";
  }
  return s.empty() ? "<span class=\"note\">none</span>" : s;
}

std::string command(const std::string& cmd) {
  return "<div class=\"cmd\"><code>" + esc(cmd) + "</code><button class=\"copy\" type=\"button\">copy</button></div>";
}

std::string summaryTable(const std::vector<const ScenarioResult*>& ordered, const HtmlOptions& o) {
  if (ordered.empty()) return "<p class=\"note\">No scenario has finished yet.</p>";
  std::string s = "<table><thead><tr><th>scenario</th><th>status</th><th>failing gates (value, threshold)</th><th>controls</th><th>rerun / bless</th></tr></thead><tbody>\n";
  for (const ScenarioResult* r : ordered) {
    const char* st = toString(r->status);
    s += std::string("<tr") + (r->status == Status::Pass ? "" : " class=\"row-fail\"") + "><td class=\"name\"><a href=\"#" + html::anchor(*r) + "\">" +
         esc(r->suite) + " / " + esc(r->name) + "</a></td><td>" + badge(st, st) + "</td><td>" + failingGates(*r) + "</td><td>" +
         controlsCell(*r) + "</td><td>" + command(rerunCommand(*r, o)) + (r->status == Status::Error ? "" : command(blessCommand(*r, o))) +
         "</td></tr>\n";
  }
  return s + "</tbody></table>";
}

std::string footer(const RunInfo& run) {
  return "<p>Written by shadowbench at " + esc(run.end.empty() ? utcNow() : run.end) +
         ". Beside this file: <a href=\"report.json\">report.json</a> (every metric), <a href=\"junit.xml\">junit.xml</a>, "
         "<a href=\"benchmark.json\">benchmark.json</a> (Google Benchmark's format, for tools/compare.py). "
         "Heat maps use the magma colour map on absolute scales, so colours compare across scenarios and runs. "
         "See docs/reports.md.</p>";
}

}  // namespace

std::string rerunCommand(const ScenarioResult& r, const HtmlOptions& o) {
  return o.program + " run " + html::shellWord(r.suiteFile) + " --scenario " + html::shellWord(r.name) +
         (o.baselineDir.empty() ? "" : " --baseline " + html::shellWord(o.baselineDir));
}

std::string blessCommand(const ScenarioResult& r, const HtmlOptions& o) {
  // --why is required by bless (cli/bless_command.cpp): the reason is recorded with the baseline.
  return o.program + " bless " + html::shellWord(o.runDir) + " --scenario " + html::shellWord(r.name) +
         (o.baselineDir.empty() ? "" : " --baseline " + html::shellWord(o.baselineDir)) + " --why 'REASON'";
}

std::string fillTemplate(std::string_view tpl, const std::map<std::string, std::string>& values) {
  std::string out;
  std::set<std::string> used;
  size_t pos = 0;
  while (true) {
    size_t open = tpl.find("{{", pos);
    if (open == std::string_view::npos) break;
    size_t close = tpl.find("}}", open);
    if (close == std::string_view::npos) throw std::invalid_argument("template: unclosed {{ at offset " + std::to_string(open));
    std::string key(tpl.substr(open + 2, close - open - 2));
    auto it = values.find(key);
    if (it == values.end()) throw std::invalid_argument("template: no value for {{" + key + "}}");
    out.append(tpl.substr(pos, open - pos));
    out += it->second;
    used.insert(key);
    pos = close + 2;
  }
  out.append(tpl.substr(pos));
  for (const auto& [key, v] : values)
    if (!used.count(key)) throw std::invalid_argument("template: {{" + key + "}} is never used");
  return out;
}

std::string reportHtml(const RunInfo& run, const std::vector<ScenarioResult>& results, const HtmlOptions& o) {
  std::vector<const ScenarioResult*> ordered;
  for (const ScenarioResult& r : results) ordered.push_back(&r);
  std::stable_sort(ordered.begin(), ordered.end(), [](const ScenarioResult* a, const ScenarioResult* b) { return severity(a->status) < severity(b->status); });
  std::string sections;
  int flips = 0;
  for (const ScenarioResult* r : ordered) {
    sections += html::scenarioSection(*r, o);
    flips += html::hasFlip(*r) && r->status != Status::Error;
  }
  std::string title = "shadowbench: ";
  int failed = 0;
  for (const ScenarioResult& r : results) failed += r.status != Status::Pass;
  title += failed ? std::to_string(failed) + " of " + std::to_string(results.size()) + " scenarios need a look" : "all " + std::to_string(results.size()) + " scenarios pass";
  return fillTemplate(templates::kReportHtml, {{"title", esc(title)},
                                               {"style", std::string(templates::kReportCss)},
                                               {"script", std::string(templates::kReportJs)},
                                               {"expect_flips", std::to_string(flips)},
                                               {"header", header(run, results)},
                                               {"summary", summaryTable(ordered, o)},
                                               {"scenarios", sections},
                                               {"footer", footer(run)}});
}

}  // namespace sb
