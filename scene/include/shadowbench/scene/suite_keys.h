#pragma once
// The keys each kind of object in a suite file may hold: the one list the parser checks objects
// against, exposed so that tests can hold the schema (suites/schema/suite.schema.json) to it in both
// directions, and every renderer setting to a test that shows it takes effect.
#include <map>
#include <string_view>
#include <vector>

namespace sb {

using KeyList = std::vector<std::string_view>;

// By kind, named as the schema's $defs are: list items by their noun ("light.spot", "geometry",
// "gate", "curve", "control"), objects below them by their path ("renderer.adaptive",
// "camera.path", "geometry.animation.clip", "light.spot.keyframes"). Generator parameters are in
// proceduralGenerators(), with their ranges.
const std::map<std::string_view, KeyList>& suiteKeys();
// One kind's keys; throws std::out_of_range for a kind the table does not have.
const KeyList& suiteKeys(std::string_view kind);

// Scenario keys `defaults` may not hold (they are per scenario), and those a control's `set` may not
// change (a control changes how the scenario renders, not what it is or how it is judged).
const KeyList& scenarioOnlyKeys();
const KeyList& controlFixedKeys();

}  // namespace sb
