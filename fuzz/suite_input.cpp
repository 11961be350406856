#include "inputs.h"

#include "shadowbench/scene/build_scene.h"
#include "shadowbench/scene/suite_parser.h"
#include "shadowbench/vocabulary/diagnostics.h"

#include <algorithm>
#include <stdexcept>

namespace sb::fuzz {

namespace {

namespace fs = std::filesystem;

constexpr const char* kDisplayName = "input.json";

// validate's promise, held for every input and not only the repository's suites: what it prints
// reads back without an error and to the same settings.
void expectRoundTrip(const Suite& suite, const fs::path& dir) {
  nlohmann::ordered_json doc{{"scenarios", nlohmann::ordered_json::array()}};
  for (const Scenario& s : suite.scenarios) doc["scenarios"].push_back(toJson(s));
  Diagnostics d;
  Suite again = parseSuiteText(doc.dump(), kDisplayName, dir, d);
  if (!d.empty()) throw std::logic_error("the resolved suite does not parse again: " + d.str() + doc.dump());
  for (size_t i = 0; i < suite.scenarios.size(); ++i) {
    if (toJson(again.scenarios.at(i)) != toJson(suite.scenarios[i]))
      throw std::logic_error("scenario " + std::to_string(i) + " reads back different: " + doc.dump());
  }
}

void buildProceduralScene(Scenario s) {
  std::erase_if(s.geometry, [](const GeometrySpec& g) { return g.procedural.empty(); });
  buildScene(s).at(0.0);
}

}  // namespace

void fuzzSuite(std::string_view bytes) {
  const fs::path dir = fs::path(SHADOWBENCH_SOURCE_DIR) / "suites";
  Diagnostics d;
  Suite suite = parseSuiteText(bytes, kDisplayName, dir, d);
  if (!d.empty()) throw InputError(std::move(d));
  expectRoundTrip(suite, dir);
  for (const Scenario& s : suite.scenarios) {
    buildProceduralScene(s);
    for (const ControlSpec& c : s.knownBad) buildProceduralScene(*c.scenario);
  }
}

}  // namespace sb::fuzz
