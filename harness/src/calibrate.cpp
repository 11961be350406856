#include "shadowbench/harness/calibrate.h"

#include "render_frames.h"

#include "shadowbench/harness/gates.h"
#include "shadowbench/scene/build_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace sb {

namespace {

// Badness: larger is worse whatever the comparison, so one computation serves both directions.
bool lowerIsBetter(Comparison c) { return c == Comparison::Less || c == Comparison::LessEqual; }
double badness(double v, Comparison c) { return lowerIsBetter(c) ? v : -v; }

std::string fmt(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

// Renders one scenario over `seeds` seed offsets and returns, per gate name, the value it read.
// `bands`: the healthy scenario, for a control (measured in its band, as the runner measures it).
std::map<std::string, std::vector<double>> gateValues(const Scenario& s, const std::vector<GateSpec>& gates, RendererEngine& renderer,
                                                      ReferenceEngine& reference, uint32_t seeds, const CalibrationOptions& o,
                                                      std::map<std::string, std::string>& keys, const Scenario* bands = nullptr) {
  Scene scene = buildScene(s);
  std::map<std::string, std::vector<double>> out;
  std::map<std::string, double> seconds;
  for (uint32_t i = 0; i < seeds; ++i) {
    Scenario shifted = s;
    shifted.seeds.base += s.seeds.offsets.front() + i;
    shifted.seeds.offsets = {0};
    Deadline deadline{Clock::now(), s.timeLimitS};
    Measurements m = renderScenario(shifted, scene, renderer, reference, {s.frames, false, timingOnlyFrames(s, s.frames)}, deadline, seconds);
    MeasureOptions measured = o.measure;
    measured.bands = bands;
    MetricMap metrics = measure(shifted, m, measured);
    for (const GateResult& r : evaluateGates(shifted, gates, metrics, passStats(m), std::nullopt)) {
      keys[r.name] = r.metric;
      if (r.value.value) out[r.name].push_back(*r.value.value);
    }
  }
  return out;
}

bool controlBounds(const ControlSpec& c, const std::string& gate) {
  return c.expectFail.empty() || std::find(c.expectFail.begin(), c.expectFail.end(), gate) != c.expectFail.end();
}

}  // namespace

const char* toString(CalibrationVerdict v) {
  switch (v) {
    case CalibrationVerdict::Sound: return "sound";
    case CalibrationVerdict::ThresholdTooTight: return "threshold too tight";
    case CalibrationVerdict::ThresholdTooLoose: return "threshold too loose";
    case CalibrationVerdict::NotSeparable: return "not separable";
    case CalibrationVerdict::NoControl: return "no control";
    case CalibrationVerdict::NoValue: return "no value";
  }
  return "?";
}

SampleSummary summarise(const std::vector<double>& values, Comparison c) {
  SampleSummary s;
  s.count = values.size();
  if (values.empty()) return s;
  for (double v : values) s.mean += v;
  s.mean /= static_cast<double>(values.size());
  double var = 0.0;
  for (double v : values) var += (v - s.mean) * (v - s.mean);
  s.sd = values.size() > 1 ? std::sqrt(var / static_cast<double>(values.size() - 1)) : 0.0;
  auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  s.worst = lowerIsBetter(c) ? *hi : *lo;
  s.best = lowerIsBetter(c) ? *lo : *hi;
  return s;
}

GateCalibration judgeGate(GateCalibration g, const CalibrationOptions& o, Comparison c) {
  if (g.healthy.count == 0) {
    g.verdict = CalibrationVerdict::NoValue;
    g.reason = "the healthy scenario gave no value for this gate";
    return g;
  }
  // In badness space: the threshold must lie above every healthy value and `margin` healthy
  // deviations above their mean, and below every control value and `margin` deviations below
  // each control's mean.
  double low = std::max(badness(g.healthy.worst, c), badness(g.healthy.mean, c) + o.margin * g.healthy.sd);
  std::optional<double> high;
  std::string nearest;
  for (const ControlCalibration& k : g.controls) {
    if (k.values.count == 0) continue;
    double h = std::min(badness(k.values.best, c), badness(k.values.mean, c) - o.margin * k.values.sd);
    if (!high || h < *high) {
      high = h;
      nearest = k.name;
    }
  }
  double t = badness(g.threshold, c);
  auto back = [&](double b) { return lowerIsBetter(c) ? b : -b; };
  // Report the interval in the metric's own direction.
  g.lowest = lowerIsBetter(c) ? std::optional(back(low)) : (high ? std::optional(back(*high)) : std::nullopt);
  g.highest = lowerIsBetter(c) ? (high ? std::optional(back(*high)) : std::nullopt) : std::optional(back(low));
  std::string healthyText = "healthy " + fmt(g.healthy.mean) + " ± " + fmt(g.healthy.sd) + " (worst " + fmt(g.healthy.worst) + ", " +
                            std::to_string(g.healthy.count) + " seeds)";
  if (!high) {
    g.verdict = t < low ? CalibrationVerdict::ThresholdTooTight : CalibrationVerdict::NoControl;
    g.suggested = back(low);
    g.reason = healthyText + "; no control bounds the gate from the failing side" +
               (t < low ? ", and the threshold " + fmt(g.threshold) + " is inside the healthy spread" : "");
    return g;
  }
  if (low >= *high) {
    g.verdict = CalibrationVerdict::NotSeparable;
    g.reason = healthyText + " overlaps control " + nearest + ": no threshold tells them apart at " + fmt(o.margin) + " sd";
    return g;
  }
  g.suggested = back((low + *high) / 2.0);
  std::string interval = "safe thresholds " + fmt(*g.lowest) + " .. " + fmt(*g.highest);
  if (t < low) {
    g.verdict = CalibrationVerdict::ThresholdTooTight;
    g.reason = healthyText + "; threshold " + fmt(g.threshold) + " would raise false alarms; " + interval;
  } else if (t >= *high) {
    g.verdict = CalibrationVerdict::ThresholdTooLoose;
    g.reason = healthyText + "; threshold " + fmt(g.threshold) + " would let control " + nearest + " pass; " + interval;
  } else {
    g.verdict = CalibrationVerdict::Sound;
    g.reason = healthyText + "; " + interval;
  }
  return g;
}

ScenarioCalibration calibrateScenario(const Suite& suite, const Scenario& s, RendererEngine& renderer, ReferenceEngine& reference,
                                      const CalibrationOptions& o) {
  ScenarioCalibration out{suite.name, s.name, {}, {}, {}};
  std::vector<GateSpec> fixed;
  for (const GateSpec& g : s.gates) {
    if (g.comparison == Comparison::Baseline) out.skipped.push_back(g.name);
    else fixed.push_back(g);
  }
  if (fixed.empty()) return out;
  try {
    std::map<std::string, std::string> keys;
    std::map<std::string, std::vector<double>> healthy = gateValues(s, fixed, renderer, reference, o.seeds, o, keys);
    std::map<std::string, std::vector<ControlCalibration>> controls;
    for (const ControlSpec& c : s.knownBad) {
      std::vector<GateSpec> bounded;
      for (const GateSpec& g : fixed)
        if (controlBounds(c, g.name)) bounded.push_back(g);
      if (bounded.empty()) continue;
      std::map<std::string, std::vector<double>> values;
      std::string error;
      try {
        std::map<std::string, std::string> ignored;
        values = gateValues(*c.scenario, bounded, renderer, reference, o.controlSeeds, o, ignored, &s);
      } catch (const std::exception& e) {
        error = e.what();
      }
      for (const GateSpec& g : bounded) controls[g.name].push_back({c.name, summarise(values[g.name], g.comparison), error});
    }
    for (const GateSpec& g : fixed) {
      GateCalibration gc;
      gc.gate = g.name;
      gc.metric = keys.count(g.name) ? keys[g.name] : g.metric;
      gc.comparison = std::string(toString(g.comparison));
      gc.threshold = g.threshold;
      gc.healthy = summarise(healthy[g.name], g.comparison);
      gc.controls = controls[g.name];
      out.gates.push_back(judgeGate(std::move(gc), o, g.comparison));
    }
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

}  // namespace sb
