#pragma once
// Reading suite files (suites/*.json, described by suites/schema/suite.schema.json).
//
// Every error found is collected with the file and the JSON path of the field; nothing is silently
// ignored (unknown keys are errors). Asset paths resolve relative to the suite file and may not
// leave the suite root: the nearest enclosing folder named `suites`, or the suite's own folder.
#include "shadowbench/vocabulary/diagnostics.h"
#include "shadowbench/scene/scenario.h"

#include <filesystem>
#include <string>
#include <string_view>

namespace sb {

// Parses what it can; `diagnostics` receives every error. The suite is usable only when no error
// was added.
Suite parseSuiteFile(const std::filesystem::path& file, Diagnostics& diagnostics);
Suite parseSuiteText(std::string_view text, const std::string& displayName, const std::filesystem::path& directory,
                     Diagnostics& diagnostics);

// Throws InputError with every diagnostic when the file has any error.
Suite loadSuite(const std::filesystem::path& file);

std::filesystem::path suiteRoot(const std::filesystem::path& suiteDirectory);

// The resolved scenario as suite JSON: every setting explicit, in the file's own units and keys.
// Parsing it back (from the same folder) gives an equal Scenario.
nlohmann::ordered_json toJson(const Scenario& scenario);

}  // namespace sb
