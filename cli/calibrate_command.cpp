// `shadowbench calibrate SUITE...`: for every fixed-threshold gate, the healthy scenario's values
// over several seeds and its controls' values, the interval a threshold may honestly sit in, and
// whether the suite's threshold is inside it. Exit 0 when every gate is sound (a gate without a
// control is listed, not failed), 1 when a threshold is too tight, too loose or cannot separate.
#include "commands.h"
#include "engine_factory.h"
#include "suite_input.h"

#include "shadowbench/harness/calibrate.h"
#include "shadowbench/harness/runner.h"
#include "shadowbench/reports/report_json.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <memory>

namespace sb::cli {

namespace {

struct CalibrateCommandOptions {
  std::vector<std::string> suites;
  std::string glob = "*";
  std::string json;
  CalibrationOptions calibration;
  EngineOptions engines;
};

nlohmann::ordered_json summaryJson(const SampleSummary& s) {
  return {{"count", s.count}, {"mean", s.mean}, {"sd", s.sd}, {"worst", s.worst}, {"best", s.best}};
}

nlohmann::ordered_json calibrationJson(const ScenarioCalibration& c) {
  nlohmann::ordered_json gates = nlohmann::ordered_json::array();
  for (const GateCalibration& g : c.gates) {
    nlohmann::ordered_json controls = nlohmann::ordered_json::array();
    for (const ControlCalibration& k : g.controls) {
      controls.push_back({{"name", k.name}, {"values", summaryJson(k.values)}});
      if (!k.error.empty()) controls.back()["error"] = k.error;
    }
    auto opt = [](const std::optional<double>& v) { return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(); };
    gates.push_back({{"gate", g.gate}, {"metric", g.metric}, {"comparison", g.comparison}, {"threshold", g.threshold},
                     {"healthy", summaryJson(g.healthy)}, {"controls", controls}, {"lowest", opt(g.lowest)},
                     {"highest", opt(g.highest)}, {"suggested", opt(g.suggested)}, {"verdict", toString(g.verdict)},
                     {"reason", g.reason}});
  }
  nlohmann::ordered_json j = {{"suite", c.suite}, {"scenario", c.scenario}, {"gates", gates}, {"skipped_baseline_gates", c.skipped}};
  if (!c.error.empty()) j["error"] = c.error;
  return j;
}

int runCalibrate(const CalibrateCommandOptions& o) {
  if (o.calibration.seeds < 2) {
    std::cerr << "error: --seeds: at least 2 seeds are needed to estimate a spread\n";
    return kExitBadInput;
  }
  std::optional<std::vector<Suite>> read = readSuites(o.suites);
  if (!read) return kExitBadInput;
  std::vector<Suite>& suites = *read;
  std::optional<Engines> engines = makeEngines(o.engines);
  if (!engines) return kExitScenarioError;
  std::unique_ptr<RendererEngine>& renderer = engines->renderer;
  std::unique_ptr<ReferenceEngine>& reference = engines->reference;
  RunOptions select;
  select.scenarioGlob = o.glob;
  nlohmann::ordered_json all = nlohmann::ordered_json::array();
  bool unsound = false, errored = false;
  for (auto [i, j] : selectScenarios(suites, select)) {
    ScenarioCalibration c = calibrateScenario(suites[i], suites[i].scenarios[j], *renderer, *reference, o.calibration);
    std::cout << c.suite << "/" << c.scenario << (c.error.empty() ? "" : ": error: " + c.error) << "\n";
    errored |= !c.error.empty();
    for (const GateCalibration& g : c.gates) {
      std::cout << "  " << toString(g.verdict) << "  gate " << g.gate << " (" << g.metric << " " << g.comparison << " " << g.threshold
                << "): " << g.reason;
      if (g.suggested) std::cout << "; suggested " << *g.suggested;
      std::cout << "\n";
      for (const ControlCalibration& k : g.controls) {
        std::cout << "      control " << k.name << ": "
                  << (k.error.empty() ? std::to_string(k.values.mean) + " ± " + std::to_string(k.values.sd) + " (best " +
                                            std::to_string(k.values.best) + ")"
                                      : "error: " + k.error)
                  << "\n";
      }
      unsound |= g.verdict == CalibrationVerdict::ThresholdTooTight || g.verdict == CalibrationVerdict::ThresholdTooLoose ||
                 g.verdict == CalibrationVerdict::NotSeparable;
    }
    for (const std::string& name : c.skipped) std::cout << "  skipped gate " << name << ": baseline gates take their tolerance from the seed spread\n";
    std::cout.flush();
    all.push_back(calibrationJson(c));
    if (!o.json.empty()) writeFileAtomically(o.json, all.dump(2) + "\n");
  }
  if (unsound) return kExitGateFailed;
  return errored ? kExitScenarioError : kExitOk;
}

}  // namespace

Command addCalibrateCommand(CLI::App& app) {
  auto o = std::make_shared<CalibrateCommandOptions>();
  CLI::App* sub = app.add_subcommand("calibrate", "Measure where each gate's threshold may sit: healthy spread over seeds against the controls");
  sub->add_option("suites", o->suites, "Suite files")->required();
  sub->add_option("--scenario", o->glob, "Only scenarios whose names match this glob");
  sub->add_option("--seeds", o->calibration.seeds, "Seed offsets for each healthy scenario (default 8)");
  sub->add_option("--control-seeds", o->calibration.controlSeeds, "Seed offsets for each control (default 4)");
  sub->add_option("--margin", o->calibration.margin, "Standard deviations a threshold keeps from either side (default 4)");
  sub->add_option("--json", o->json, "Also write the calibration as JSON to this file");
  sub->add_option("--device", o->engines.device, "Vulkan device name or index");
  sub->add_option("--cache", o->engines.cache, "Reference cache folder");
  return {sub, [o] { return runCalibrate(*o); }};
}

}  // namespace sb::cli
