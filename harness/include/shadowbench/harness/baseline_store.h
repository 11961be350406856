#pragma once
// Baselines in a folder: <dir>/<suite>/<scenario>.json, each a scenario's metrics, their spread
// over seed offsets and its timing samples, with who blessed it, why, from which commit and run.
// The default folder is `baselines/` beside the suite file. (The results database will hold the
// same records.)
#include "shadowbench/harness/gates.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>

namespace sb {

constexpr int kBaselineSchemaVersion = 1;

struct StoredBaseline {
  BaselineScenario data;
  BlessInfo blessed;
};

std::filesystem::path defaultBaselineDir(const std::string& suiteFile);
std::filesystem::path baselineFile(const std::filesystem::path& dir, const std::string& suite, const std::string& scenario);

// Nothing when the file does not exist; InputError naming the file and field when it is corrupt.
std::optional<StoredBaseline> loadBaseline(const std::filesystem::path& dir, const std::string& suite, const std::string& scenario);
void saveBaseline(const std::filesystem::path& dir, const std::string& suite, const std::string& scenario, const StoredBaseline& b);

nlohmann::ordered_json baselineJson(const std::string& suite, const std::string& scenario, const StoredBaseline& b);

}  // namespace sb
