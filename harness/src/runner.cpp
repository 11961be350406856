#include "shadowbench/harness/runner.h"

#include "previews.h"
#include "render_frames.h"

#include "shadowbench/scene/build_scene.h"
#include "shadowbench/vocabulary/exit_codes.h"
#include "shadowbench/vocabulary/metric_catalogue.h"

#include <fnmatch.h>

#include <chrono>
#include <csignal>
#include <cmath>
#include <ctime>
#include <set>
#include <stdexcept>

namespace sb {

namespace {

// The gates a control is expected to fail: its expect_fail list, or every gate.
std::vector<GateSpec> controlGates(const Scenario& s, const ControlSpec& c) {
  if (c.expectFail.empty()) return s.gates;
  std::vector<GateSpec> out;
  for (const GateSpec& g : s.gates)
    if (std::find(c.expectFail.begin(), c.expectFail.end(), g.name) != c.expectFail.end()) out.push_back(g);
  return out;
}

// A control is judged against the healthy scenario of the same run: baseline gates compare with it
// (same host, same build, minutes apart), so a known delay in a pass must fail the cost gate.
ControlResult runControl(const Scenario& s, const ControlSpec& c, const BaselineScenario& healthy, RendererEngine& renderer,
                         ReferenceEngine& reference, const RunOptions& o, const Deadline& deadline,
                         std::map<std::string, double>& seconds) {
  ControlResult r{c.name, c.description, {}, ControlVerdict::Error, {}};
  try {
    const Scenario& patched = *c.scenario;
    Scene scene = buildScene(patched);
    const std::vector<GateSpec> gates = controlGates(s, c);
    // Timing-only frames exist for pass costs: a control whose gates read none judges its timed
    // frames alone (on sponza-sun 48 frames, 4 s, that no verdict read).
    const bool readsPassTimes = std::any_of(gates.begin(), gates.end(), [](const GateSpec& g) {
      const MetricInfo* info = findMetric(g.metric);
      return info && info->needsPass;
    });
    // Only what its gates read: no nightly control reads FLIP, and measuring everything took the
    // nightly's metrics to 6.6 s where this takes 2.7 s.
    MeasureOptions measured = o.measure;
    const std::vector<std::string> keys = gateMetricKeys(patched, gates);
    measured.only.emplace(keys.begin(), keys.end());
    measured.bands = &s;  // the blend regions where the healthy scenario puts its band
    // Like the scenario itself, an undecided control is rerun with twice the frames, as often as
    // the scenario may be: a noisy machine must not turn a working cost gate into "inconclusive".
    uint32_t frames = patched.frames;
    for (uint32_t attempt = 0;; ++attempt) {
      const uint32_t timingOnly = readsPassTimes ? timingOnlyFrames(patched, frames) : 0;
      Measurements m = renderScenario(patched, scene, renderer, reference, {frames, false, timingOnly}, deadline, seconds);
      auto t = Clock::now();
      MetricMap metrics = measure(patched, m, measured);
      r.gates = evaluateGates(patched, gates, metrics, passStats(m), healthy);
      seconds["metrics"] += secondsSince(t);
      bool anyFail = false, anyInconclusive = false;
      for (const GateResult& g : r.gates) {
        anyFail |= g.verdict == Verdict::Fail;
        anyInconclusive |= g.verdict == Verdict::Inconclusive;
      }
      r.verdict = anyFail ? ControlVerdict::FailsAsExpected : anyInconclusive ? ControlVerdict::Inconclusive : ControlVerdict::Passed;
      if (r.verdict != ControlVerdict::Inconclusive || attempt >= o.maxReruns) break;
      frames *= 2;
    }
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  return r;
}

// Each curve: the scenario again at every value of its sweep, and the gated run as its own point.
std::vector<Curve> measureCurves(const Scenario& s, const Scene& scene, const MetricMap& gated, RendererEngine& renderer,
                                 ReferenceEngine& reference, const RunOptions& o, const Deadline& deadline,
                                 std::map<std::string, double>& seconds) {
  std::vector<Curve> out;
  auto point = [](const MetricMap& m, const CurveSpec& c) -> std::optional<std::pair<double, double>> {
    auto x = m.find(c.x), y = m.find(c.y);
    if (x == m.end() || y == m.end() || !x->second.value || !y->second.value) return std::nullopt;
    return std::pair{*x->second.value, *y->second.value};
  };
  for (const CurveSpec& c : s.curves) {
    Curve curve{c.name, c.x, c.y, {{"fixed " + std::string(toString(c.vary)), {}}, {"this scenario", {}}}};
    for (double v : c.values) {
      Scenario swept = s;
      swept.renderer.raysPerPixel = static_cast<uint32_t>(v);
      swept.renderer.adaptive.enabled = false;
      Measurements m = renderScenario(swept, scene, renderer, reference, {s.frames, false}, deadline, seconds);
      if (auto p = point(measure(swept, m, o.measure), c)) curve.series[0].points.push_back(*p);
    }
    if (auto p = point(gated, c)) curve.series[1].points.push_back(*p);
    out.push_back(std::move(curve));
  }
  return out;
}

// Standard deviation of each metric present in every run.
std::map<std::string, double> spreadOver(const std::vector<MetricMap>& runs) {
  std::map<std::string, double> out;
  if (runs.size() < 2) return out;
  for (const auto& [key, first] : runs.front()) {
    std::vector<double> v;
    for (const MetricMap& m : runs) {
      auto it = m.find(key);
      if (it == m.end() || !it->second.value) break;
      v.push_back(*it->second.value);
    }
    if (v.size() != runs.size()) continue;
    out[key] = sampleStdDev(v);
  }
  return out;
}

void runOne(const Suite& suite, const Scenario& s, RendererEngine& renderer, ReferenceEngine& reference,
            const BaselineLookup& baselines, const RunOptions& o, ScenarioResult& r) {
  Deadline deadline{Clock::now(), s.timeLimitS};
  Scene scene = buildScene(s);
  std::optional<BaselineScenario> baseline = baselines ? baselines(suite, s) : std::nullopt;
  // Fixed seeds make plain reruns identical; runs over several seed offsets show each metric's
  // noise. The first offset's run is the one gated and reported.
  std::vector<MetricMap> perOffset;
  for (size_t i = 1; i < (o.gatesOnly ? 1 : s.seeds.offsets.size()); ++i) {
    Scenario shifted = s;
    shifted.seeds.base += s.seeds.offsets[i];
    shifted.seeds.offsets = {0};
    Measurements m = renderScenario(shifted, scene, renderer, reference, {s.frames, false}, deadline, r.harnessSeconds);
    perOffset.push_back(measure(shifted, m, o.measure));
  }
  Scenario first = s;
  first.seeds.base += s.seeds.offsets.front();
  uint32_t frames = s.frames;
  for (uint32_t attempt = 0;; ++attempt) {
    // Cost samples beyond the timed frames are for cost gates: a gates-only run without a baseline has
    // none that can decide, so it leaves them out.
    const uint32_t timingOnly = o.gatesOnly && !baseline ? 0 : timingOnlyFrames(first, frames);
    Measurements m = renderScenario(first, scene, renderer, reference, {frames, true, timingOnly}, deadline, r.harnessSeconds);
    auto t = Clock::now();
    r.metrics = measure(first, m, o.measure);
    r.passes = passStats(m);
    r.counters = m.frames.empty() ? std::map<std::string, double>{} : m.frames.back().counters;
    r.gates = evaluateGates(first, s.gates, r.metrics, r.passes, baseline);
    r.baseline = baselineValues(s.gates, baseline);
    r.harnessSeconds["metrics"] += secondsSince(t);
    auto io = Clock::now();
    writeImages(o, suite, s, m, r);
    r.harnessSeconds["io"] += secondsSince(io);
    bool inconclusive = std::any_of(r.gates.begin(), r.gates.end(), [](const GateResult& g) { return g.verdict == Verdict::Inconclusive; });
    bool failed = std::any_of(r.gates.begin(), r.gates.end(), [](const GateResult& g) { return g.verdict == Verdict::Fail; });
    if (!inconclusive || failed || attempt >= o.maxReruns) break;
    frames *= 2;  // more samples settle a cost comparison; quality metrics are unchanged by it
  }
  perOffset.insert(perOffset.begin(), r.metrics);
  r.metricSpread = spreadOver(perOffset);
  if (o.gatesOnly) {
    r.status = scenarioStatus(r.gates, {});
    return;
  }
  r.curves = measureCurves(first, scene, r.metrics, renderer, reference, o, deadline, r.harnessSeconds);
  BaselineScenario healthy;
  healthy.metrics = r.metrics;
  healthy.passes = r.passes;
  healthy.metricSpread = r.metricSpread;
  for (const ControlSpec& c : s.knownBad) {
    r.controls.push_back(runControl(s, c, healthy, renderer, reference, o, deadline, r.harnessSeconds));
  }
  r.status = scenarioStatus(r.gates, r.controls);
}

}  // namespace

std::vector<std::pair<size_t, size_t>> selectScenarios(const std::vector<Suite>& suites, const RunOptions& o) {
  std::vector<std::pair<size_t, size_t>> out;
  size_t index = 0;
  for (size_t i = 0; i < suites.size(); ++i) {
    for (size_t j = 0; j < suites[i].scenarios.size(); ++j) {
      if (fnmatch(o.scenarioGlob.c_str(), suites[i].scenarios[j].name.c_str(), 0) != 0) continue;
      if (index++ % o.shardCount == o.shardIndex) out.emplace_back(i, j);
    }
  }
  return out;
}

ScenarioResult resultOf(const Suite& suite, const Scenario& s) {
  ScenarioResult r;
  r.name = s.name;
  r.suite = suite.name;
  r.suiteFile = suite.file;
  r.description = s.description;
  return r;
}

ScenarioResult runScenario(const Suite& suite, const Scenario& s, RendererEngine& renderer, ReferenceEngine& reference,
                           const BaselineLookup& baselines, const RunOptions& o) {
  ScenarioResult r = resultOf(suite, s);
  auto start = Clock::now();
  try {
    runOne(suite, s, renderer, reference, baselines, o, r);
  } catch (const std::exception& e) {
    r.status = Status::Error;
    r.error = e.what();
  }
  r.seconds = secondsSince(start);
  return r;
}

RunSummary runSuites(const std::vector<Suite>& suites, RendererEngine& renderer, ReferenceEngine& reference,
                     const BaselineLookup& baselines, const RunOptions& o, ResultSink& sink) {
  RunSummary summary;
  RunInfo run = o.run;
  sink.runBegin(run);
  for (auto [i, j] : selectScenarios(suites, o)) {
    ScenarioResult r = runScenario(suites[i], suites[i].scenarios[j], renderer, reference, baselines, o);
    sink.scenarioDone(r);
    summary.results.push_back(std::move(r));
  }
  summary.exitCode = exitCodeFor(summary.results);
  run.end = utcNow();
  run.exitCode = summary.exitCode;
  sink.runFinish(run);
  return summary;
}

std::string utcNow() { return utcIso(std::chrono::system_clock::to_time_t(std::chrono::system_clock::now())); }

std::string utcIso(std::time_t t) {
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

int exitCodeFor(const std::vector<ScenarioResult>& results) {
  bool failed = false, errored = false, inconclusive = false;
  for (const ScenarioResult& r : results) {
    failed |= r.status == Status::Fail;
    errored |= r.status == Status::Error;
    inconclusive |= r.status == Status::Inconclusive;
  }
  if (failed) return kExitGateFailed;
  if (errored) return kExitScenarioError;
  if (inconclusive) return kExitInconclusive;
  return kExitOk;
}

int interruptedExitCode(int signal) { return kExitSignalBase + signal; }

int runExitCode(const RunInfo& run, const std::vector<ScenarioResult>& results) {
  return run.interruptedBy != 0 ? interruptedExitCode(run.interruptedBy) : exitCodeFor(results);
}

std::string_view interruptSignalName(int signal) {
  switch (signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    default: return {};
  }
}

}  // namespace sb
