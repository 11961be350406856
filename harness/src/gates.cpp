#include "shadowbench/harness/gates.h"

#include "shadowbench/harness/measure.h"
#include "shadowbench/harness/statistics.h"
#include "shadowbench/vocabulary/metric_catalogue.h"

#include <cmath>
#include <cstdio>

namespace sb {

namespace {

std::string fmt(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

bool compare(Comparison c, double v, double t) {
  switch (c) {
    case Comparison::Less: return v < t;
    case Comparison::LessEqual: return v <= t;
    case Comparison::Greater: return v > t;
    case Comparison::GreaterEqual: return v >= t;
    case Comparison::Baseline: return false;
  }
  return false;
}

GateResult absoluteGate(const GateSpec& g, const std::string& key, const MetricValue& value) {
  GateResult r{g.name, key, std::string(toString(g.comparison)), g.threshold, value, Verdict::Inconclusive, {}};
  if (!value.value) {
    r.reason = "no value: " + value.note;
    return r;
  }
  bool ok = compare(g.comparison, *value.value, g.threshold);
  r.verdict = ok ? Verdict::Pass : Verdict::Fail;
  r.reason = key + " = " + fmt(*value.value) + (ok ? ", " : ", not ") + r.comparison + " " + fmt(g.threshold);
  if (!ok && !value.note.empty()) r.reason += ": " + value.note;
  return r;
}

GateResult baselineGate(const GateSpec& g, const std::string& key, const MetricValue& value, const MetricInfo* info,
                        const std::map<std::string, PassStats>& passes, const std::optional<BaselineScenario>& baseline) {
  GateResult r{g.name, key, "baseline", g.threshold, value, Verdict::Inconclusive, {}};
  if (!baseline) {
    r.verdict = Verdict::Skipped;
    r.reason = "no baseline for this scenario: `shadowbench bless` a run to make one";
    return r;
  }
  if (baseline->fromHistory && baseline->historyRuns < baseline->history.minRuns) {
    r.verdict = Verdict::Skipped;
    r.reason = "the store holds " + std::to_string(baseline->historyRuns) + " comparable runs of this scenario, fewer than the " +
               std::to_string(baseline->history.minRuns) + " a baseline from history needs";
    return r;
  }
  if (info && info->needsPass && baseline->fromHistory) {
    auto run = passes.find(g.pass);
    if (run == passes.end()) {
      r.reason = "no timing samples of pass " + g.pass + " in this run";
      return r;
    }
    auto h = baseline->passHistoryMs.find(g.pass);
    HistoryOptions o = baseline->history;
    o.minEffect = g.threshold;
    HistoryComparison c =
        compareWithHistory(h == baseline->passHistoryMs.end() ? std::vector<double>{} : h->second, lowerQuartile(run->second.samplesMs), o);
    r.verdict = c.verdict;
    r.reason = c.reason;
    return r;
  }
  if (info && info->needsPass) {
    auto base = baseline->passes.find(g.pass);
    auto run = passes.find(g.pass);
    if (base == baseline->passes.end() || run == passes.end()) {
      r.reason = "no timing samples of pass " + g.pass + (base == baseline->passes.end() ? " in the baseline" : " in this run");
      return r;
    }
    CostOptions o;
    o.minEffect = g.threshold;
    CostComparison c = compareCosts(base->second.samplesMs, run->second.samplesMs, o);
    r.verdict = c.verdict;
    r.reason = c.reason;
    return r;
  }
  auto base = baseline->metrics.find(key);
  if (!value.value || base == baseline->metrics.end() || !base->second.value) {
    r.reason = !value.value ? "no value: " + value.note : "the baseline has no value for " + key;
    return r;
  }
  double b = *base->second.value, v = *value.value;
  // Tolerance: the relative threshold, or three times the metric's spread over seed offsets when
  // that is larger (a noisier metric needs a larger change to count).
  auto spread = baseline->metricSpread.find(key);
  double tol = std::max(g.threshold * std::abs(b), spread == baseline->metricSpread.end() ? 0.0 : 3.0 * spread->second);
  bool higherIsBetter = info && info->higherIsBetter;
  bool worse = higherIsBetter ? v < b - tol : v > b + tol;
  r.verdict = worse ? Verdict::Fail : Verdict::Pass;
  r.reason = key + " = " + fmt(v) + " against baseline " + fmt(b) + " (tolerance " + fmt(tol) + ")" + (worse ? ": worse" : "");
  return r;
}

// The metric keys a gate reads: one for a cost, one per light it covers otherwise.
std::vector<std::string> gateKeys(const Scenario& s, const GateSpec& g, const MetricInfo* info) {
  std::vector<std::string> keys;
  if (info && info->kind != MetricKind::Image && info->kind != MetricKind::Temporal) {
    keys.push_back(costKey(g.metric, g.pass));
  } else {
    for (uint32_t l = 0; l < s.lights.size(); ++l)
      if (g.light < 0 || static_cast<uint32_t>(g.light) == l) keys.push_back(metricKey(g.metric, g.buffer, g.region, l, g.against));
  }
  return keys;
}

// A versus gate's keys on its second buffer, one beside each of gateKeys' (empty without versus).
std::vector<std::string> versusKeys(const Scenario& s, const GateSpec& g, const MetricInfo* info) {
  if (!g.versus) return {};
  GateSpec other = g;
  other.buffer = *g.versus;
  return gateKeys(s, other, info);
}

int severity(Verdict v) { return v == Verdict::Fail ? 3 : v == Verdict::Inconclusive ? 2 : v == Verdict::Pass ? 1 : 0; }

// Between two lights' results of one verdict, whether `a` is nearer failing (or further past it) than
// `b`: so a gate over every light reports the light that decides it, and calibrate measures that one.
bool worseThan(const GateSpec& g, const GateResult& a, const GateResult& b) {
  if (severity(a.verdict) != severity(b.verdict)) return severity(a.verdict) > severity(b.verdict);
  if (g.comparison == Comparison::Baseline || !a.value.value || !b.value.value) return false;
  const bool lowerIsBetter = g.comparison == Comparison::Less || g.comparison == Comparison::LessEqual;
  return lowerIsBetter ? *a.value.value > *b.value.value : *a.value.value < *b.value.value;
}

}  // namespace

std::vector<GateResult> evaluateGates(const Scenario& s, const std::vector<GateSpec>& gates, const MetricMap& metrics,
                                      const std::map<std::string, PassStats>& passes,
                                      const std::optional<BaselineScenario>& baseline) {
  std::vector<GateResult> out;
  for (const GateSpec& g : gates) {
    const MetricInfo* info = findMetric(g.metric);
    std::vector<std::string> keys = gateKeys(s, g, info);
    // A gate over every light holds for each: its result is the worst light's, the one nearest failing.
    GateResult worst;
    bool first = true;
    auto find = [&](const std::string& key) {
      auto it = metrics.find(key);
      return it == metrics.end() ? MetricValue::none("the run did not measure " + key) : it->second;
    };
    const std::vector<std::string> others = versusKeys(s, g, info);
    for (size_t k = 0; k < keys.size(); ++k) {
      const std::string& key = keys[k];
      MetricValue value = find(key);
      std::string read = key;
      if (g.versus) {  // the difference of the two buffers' values, null with the first missing one's reason
        const std::string& other = others[k];
        const MetricValue b = find(other);
        read = key + " - " + other;
        value = !value.value ? value : !b.value ? b : MetricValue::of(*value.value - *b.value);
      }
      GateResult r = g.comparison == Comparison::Baseline ? baselineGate(g, read, value, info, passes, baseline) : absoluteGate(g, read, value);
      if (first || worseThan(g, r, worst)) worst = r;
      first = false;
    }
    if (first) worst = {g.name, g.metric, std::string(toString(g.comparison)), g.threshold, MetricValue::none("no light"), Verdict::Inconclusive, "the scenario has no light this gate reads"};
    out.push_back(std::move(worst));
  }
  return out;
}

std::vector<std::string> baselineMetricKeys(const Scenario& s) {
  std::vector<std::string> out;
  for (const GateSpec& g : s.gates) {
    const MetricInfo* info = findMetric(g.metric);
    if (g.comparison != Comparison::Baseline || (info && info->needsPass)) continue;
    for (std::string& k : gateKeys(s, g, info)) out.push_back(std::move(k));
  }
  return out;
}

std::vector<std::string> gateMetricKeys(const Scenario& s, const std::vector<GateSpec>& gates) {
  std::vector<std::string> out;
  for (const GateSpec& g : gates) {
    const MetricInfo* info = findMetric(g.metric);
    for (std::string& k : versusKeys(s, g, info)) out.push_back(std::move(k));
    for (std::string& k : gateKeys(s, g, info)) out.push_back(std::move(k));
  }
  return out;
}

std::optional<BaselineValues> baselineValues(const std::vector<GateSpec>& gates, const std::optional<BaselineScenario>& baseline) {
  if (!baseline || (baseline->fromHistory && baseline->historyRuns == 0)) return std::nullopt;
  const BaselineScenario& b = *baseline;
  const BlessInfo& s = b.source;
  BaselineValues v{{}, {}, s.by, s.why, s.commit, s.at, s.runId, b.fromHistory, b.historyRuns};
  for (const GateSpec& g : gates)
    if (auto it = b.metrics.find(g.metric); it != b.metrics.end()) v.metrics[g.metric] = it->second;
  if (b.fromHistory) {
    for (const auto& [pass, history] : b.passHistoryMs)
      if (!history.empty()) v.passMedianMs[pass] = median(history);
  } else {
    for (const auto& [pass, p] : b.passes) v.passMedianMs[pass] = p.medianMs;
  }
  return v;
}

size_t costGateCount(const std::vector<Suite>& suites) {
  size_t n = 0;
  for (const Suite& suite : suites)
    for (const Scenario& s : suite.scenarios)
      for (const GateSpec& g : s.gates) {
        const MetricInfo* info = findMetric(g.metric);
        n += g.comparison == Comparison::Baseline && info && info->needsPass;
      }
  return n;
}

Status scenarioStatus(const std::vector<GateResult>& gates, const std::vector<ControlResult>& controls) {
  bool failed = false, inconclusive = false;
  for (const GateResult& g : gates) {
    failed |= g.verdict == Verdict::Fail;
    inconclusive |= g.verdict == Verdict::Inconclusive;
  }
  for (const ControlResult& c : controls) {
    failed |= c.verdict == ControlVerdict::Passed || c.verdict == ControlVerdict::Error;
    inconclusive |= c.verdict == ControlVerdict::Inconclusive;
  }
  return failed ? Status::Fail : inconclusive ? Status::Inconclusive : Status::Pass;
}

}  // namespace sb
