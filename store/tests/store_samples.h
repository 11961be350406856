#pragma once
// Runs and scenarios for the store's tests, small and fully populated (a null metric with its
// reason, a control with its own gates, timing samples, counters).
#include "shadowbench/harness/run_info.h"
#include "shadowbench/harness/scenario_result.h"

#include <string>

namespace sb::store::test {

inline RunInfo sampleRun(const std::string& id, const std::string& start, const std::string& branch = "main",
                         const std::string& cpu = "AMD EPYC 7B13") {
  RunInfo r;
  r.id = id;
  r.group = "group-" + id;
  r.suites = {"suites/smoke.json"};
  r.suiteHash = "da39a3ee5e6b4b0d3255bfef95601890afd80709";
  r.start = start;
  r.commit = "0123abcd";
  r.branch = branch;
  r.host = "ci-runner-1";
  r.cpuModel = cpu;
  r.device = {"llvmpipe (LLVM 15.0.6, 256 bits)", "llvmpipe", "25.0.7", "25.0.7"};
  return r;
}

inline ScenarioResult sampleScenario(const std::string& name, double shadowsMs, Status status = Status::Pass) {
  ScenarioResult r;
  r.name = name;
  r.suite = "smoke";
  r.suiteFile = "suites/smoke.json";
  r.status = status;
  r.seconds = 12.5;
  r.metrics["rmse/visibility/all/light0"] = MetricValue::of(0.0123456789012345);
  r.metrics["psnr/visibility/umbra/light0"] = MetricValue::none("PSNR of identical images");
  r.metricSpread["rmse/visibility/all/light0"] = 0.001;
  r.passes["shadows"] = PassStats{shadowsMs, {shadowsMs - 0.5, shadowsMs, shadowsMs + 0.25}};
  r.passes["gbuffer"] = PassStats{1.25, {1.0, 1.25, 1.5}};
  r.counters["rays_cast"] = 57600;
  GateResult g{"flicker", "temporal_std/visibility/all/light0", "<=", 0.02, MetricValue::of(0.01), Verdict::Pass, ""};
  r.gates = {g};
  ControlResult c;
  c.name = "jittered-depth";
  c.verdict = ControlVerdict::FailsAsExpected;
  GateResult cg = g;
  cg.value = MetricValue::of(0.2);
  cg.verdict = Verdict::Fail;
  cg.reason = "0.2 > 0.02";
  c.gates = {cg};
  r.controls = {c};
  return r;
}

}  // namespace sb::store::test
