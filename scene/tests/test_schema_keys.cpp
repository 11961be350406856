// The suite schema and the parser accept the same keys: each kind in the parser's key table
// (suiteKeys) is a $def of suites/schema/suite.schema.json with exactly those properties, each
// object $def is a kind, and generator parameters match proceduralGenerators(), ranges included.
// The schema's value rules are tested in suites/schema/test_schema.py.
#include "shadowbench/scene/procedural.h"
#include "shadowbench/scene/suite_keys.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <string>

namespace sb {
namespace {

using Json = nlohmann::json;
using Keys = std::set<std::string>;

const Json& schema() {
  static const Json s = [] {
    std::ifstream in(std::string(SHADOWBENCH_SOURCE_DIR) + "/suites/schema/suite.schema.json");
    return Json::parse(in);
  }();
  return s;
}

const Json& defs() { return schema().at("$defs"); }

Keys propertiesOf(const Json& def) {
  Keys out;
  if (def.contains("properties"))
    for (const auto& [k, v] : def.at("properties").items()) out.insert(k);
  return out;
}

Keys asSet(const KeyList& keys) { return Keys(keys.begin(), keys.end()); }

// Views of the scenario definition (it, less some keys), not kinds of their own.
const std::set<std::string> kViews = {"defaults", "control.set"};
const std::string kParams = "geometry.params.";

TEST(SchemaKeys, EveryParserKindIsADefWithTheSameKeys) {
  for (const auto& [kind, keys] : suiteKeys()) {
    const std::string name(kind);
    ASSERT_TRUE(defs().contains(name)) << "the parser's kind " << name << " has no $defs entry in the schema";
    const Json& def = defs().at(name);
    EXPECT_EQ(def.value("additionalProperties", true), false) << name << ": the schema must refuse unknown keys, as the parser does";
    Keys inParser = asSet(keys), inSchema = propertiesOf(def);
    for (const std::string& k : inParser) EXPECT_TRUE(inSchema.count(k)) << name << "." << k << " is read by the parser but not in the schema";
    for (const std::string& k : inSchema) EXPECT_TRUE(inParser.count(k)) << name << "." << k << " is in the schema but the parser refuses it";
  }
}

TEST(SchemaKeys, EveryObjectDefIsAParserKind) {
  for (const auto& [name, def] : defs().items()) {
    if (!def.contains("properties") || kViews.count(name) || name.rfind(kParams, 0) == 0) continue;
    EXPECT_TRUE(suiteKeys().count(name)) << "$defs/" << name << " has properties but the parser has no such kind";
  }
  EXPECT_EQ(schema().at("$ref"), "#/$defs/suite");
}

// A view forbids exactly the listed keys (each `false`) and takes the rest from the scenario.
void expectView(const std::string& name, const KeyList& forbidden) {
  const Json& def = defs().at(name);
  EXPECT_EQ(def.at("$ref"), "#/$defs/scenario") << name;
  Keys falseKeys;
  for (const auto& [k, v] : def.at("properties").items()) {
    EXPECT_EQ(v, false) << name << "." << k;
    falseKeys.insert(k);
  }
  EXPECT_EQ(falseKeys, asSet(forbidden)) << name;
}

TEST(SchemaKeys, DefaultsAndControlPatchesForbidWhatTheParserForbids) {
  expectView("defaults", scenarioOnlyKeys());
  expectView("control.set", controlFixedKeys());
}

TEST(SchemaKeys, GeneratorParametersMatchTheGeneratorTable) {
  Keys generators, inSchema;
  for (const GeneratorInfo& g : proceduralGenerators()) {
    generators.insert(g.name);
    ASSERT_TRUE(defs().contains(kParams + g.name)) << g.name;
    const Json& def = defs().at(kParams + g.name);
    Keys names;
    for (const ParamSpec& p : g.params) {
      names.insert(p.name);
      ASSERT_TRUE(def.at("properties").contains(p.name)) << g.name << "." << p.name << " is not in the schema";
      const Json& s = def.at("properties").at(p.name);
      EXPECT_EQ(s.at("type"), p.integer ? "integer" : "number") << g.name << "." << p.name;
      EXPECT_EQ(s.at("minimum").get<double>(), p.min) << g.name << "." << p.name;
      EXPECT_EQ(s.at("maximum").get<double>(), p.max) << g.name << "." << p.name;
    }
    EXPECT_EQ(propertiesOf(def), names) << g.name;
    EXPECT_EQ(def.value("additionalProperties", true), false) << g.name;
  }
  for (const auto& [name, def] : defs().items())
    if (name.rfind(kParams, 0) == 0) inSchema.insert(name.substr(kParams.size()));
  EXPECT_EQ(inSchema, generators) << "a $defs/geometry.params.* entry without a generator, or the reverse";
  const Json& names = defs().at("geometry").at("properties").at("procedural").at("enum");
  EXPECT_EQ(Keys(names.begin(), names.end()), generators);
}

}  // namespace
}  // namespace sb
