#pragma once
// The JSON the service's API answers with (docs/api.yaml describes each): runs, series and the
// history analysis's findings, built from the store's types. `shadowbench history --json` prints
// the same findings.
#include "shadowbench/store/series.h"
#include "shadowbench/store/store.h"

#include <nlohmann/json.hpp>

#include <vector>

namespace sb::service {

using Json = nlohmann::ordered_json;

Json runJson(const store::StoredRun& r);
Json findingJson(const store::Finding& f);
Json findingsJson(const std::vector<store::Finding>& findings);
// One series: its key, name, values oldest first (with their seed spread), its gates, its findings.
Json seriesJson(const store::KeyedSeries& s, const std::vector<store::Finding>& findings);

}  // namespace sb::service
