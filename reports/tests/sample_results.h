#pragma once
// The results the reports tests write: a passing scenario with a baseline, images and a curve
// fixture, one whose control lost its power, and one that errored.
#include "shadowbench/harness/scenario_result.h"
#include "shadowbench/reports/report_json.h"

#include <vector>

namespace sb {

inline std::vector<ScenarioResult> sampleResults() {
  ScenarioResult pass;
  pass.name = "jitter-flicker";
  pass.suite = "smoke";
  pass.suiteFile = "suites/smoke.json";
  pass.metricSpread["rmse/visibility/all/light0"] = 0.0011;
  pass.description = "grazing ground";
  pass.status = Status::Pass;
  pass.metrics["rmse/visibility/all/light0"] = MetricValue::of(0.0125);
  pass.metrics["psnr/visibility/lit/light0"] = MetricValue::none("the images are identical in this region: PSNR is infinite");
  pass.gates.push_back({"flicker", "temporal_std_excess/visibility/all/light0", "<=", 0.01, MetricValue::of(0.002), Verdict::Pass,
                        "temporal_std_excess/visibility/all/light0 = 0.002, <= 0.01"});
  pass.passes["shadows"] = {1.5, {1.4, 1.5, 1.6}};
  pass.counters["rays_cast"] = 14400;
  pass.controls.push_back({"jittered-depth", "origins jitter",
                           {{"flicker", "temporal_std_excess/visibility/all/light0", "<=", 0.01, MetricValue::of(0.04), Verdict::Fail,
                             "temporal_std_excess/visibility/all/light0 = 0.04, not <= 0.01"}},
                           ControlVerdict::FailsAsExpected, ""});
  pass.images["renderer"] = "smoke/jitter-flicker/renderer.png";
  pass.images["reference"] = "smoke/jitter-flicker/reference.png";
  pass.images["flip"] = "smoke/jitter-flicker/flip.png";
  pass.imageScales["flip"] = 1.0;
  pass.baseline = BaselineValues{{{"temporal_std_excess/visibility/all/light0", MetricValue::of(0.0025)}},
                                 {{"shadows", 1.4}},
                                 "ci-bot",
                                 "first baseline",
                                 "0123abcd",
                                 "2026-12-12T10:00:00Z",
                                 "20261212-100000-1"};
  // A fixture, not a measurement: no scenario measures curves yet.
  pass.curves.push_back({"rays per pixel against FLIP", "rays per pixel", "flip_mean",
                         {{"adaptive", {{1, 0.2}, {2, 0.12}, {4, 0.07}}}, {"uniform", {{1, 0.2}, {2, 0.15}, {4, 0.1}}}}});
  pass.seconds = 2.5;
  pass.harnessSeconds["render"] = 1.5;
  ScenarioResult weak = pass;
  weak.name = "weak-control";
  weak.status = Status::Fail;
  weak.controls[0].verdict = ControlVerdict::Passed;
  weak.controls[0].gates[0].verdict = Verdict::Pass;
  weak.baseline.reset();
  weak.curves.clear();
  ScenarioResult err;
  err.name = "broken-asset";
  err.suite = "smoke";
  err.suiteFile = "suites/smoke.json";
  err.description = "a scenario whose asset went missing";
  err.status = Status::Error;
  err.error = "suites/smoke.json: scenarios[3].geometry[0].gltf: cannot read <file> & \"quotes\"";
  return {pass, weak, err};
}

inline RunInfo sampleRun() {
  RunInfo r;
  r.id = "20261213-165500-ab12";
  r.group = "nightly-20261213";
  r.suites = {"suites/smoke.json"};
  r.suiteHash = "5b0a9e11c3d2e1f0";
  r.start = "2026-12-13T16:55:00Z";
  r.end = "2026-12-13T16:56:40Z";
  r.commit = "0123abcd";
  r.branch = "main";
  r.host = "ci-runner-1";
  r.cpuModel = "AMD EPYC 7B13";
  r.workloadMs = {{"reference", 21.5}, {"renderer", 1.25}};
  r.device = {"llvmpipe (LLVM 15.0.6, 256 bits)", "llvmpipe", "25.0.7", "25.0.7"};
  r.exitCode = 1;
  return r;
}

}  // namespace sb
