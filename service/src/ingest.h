#pragma once
// Ingest: a run folder a CI runner posts (POST /api/runs), checked whole before anything is
// stored, then written as the store writes a local run and analysed (docs/service.md).
#include "shadowbench/store/store.h"

#include <string>
#include <utility>
#include <vector>

namespace sb::service {

struct Upload {
  std::string report;                                          // report.json's text
  std::vector<std::pair<std::string, std::string>> artefacts;  // path in the run folder, bytes
};

struct Reply {
  int status = 200;
  std::string body;  // JSON
};

// A JSON error body: {"error": message}.
Reply errorReply(int status, const std::string& message);

// 201 with the run's id, its scenario count and the analysis's new findings; 400 naming the field
// for a malformed report, an unfinished run or an artefact path that leaves the run folder; 409
// for a run the store holds already; 500 when the store fails midway (the run then stays
// incomplete, never part of a history).
Reply ingest(store::Store& store, const Upload& upload);

// A path inside the run folder, as the store keys it: relative, normalised, no "..", no NUL.
// Empty when `path` is none of that.
std::string artefactPath(const std::string& path);

}  // namespace sb::service
