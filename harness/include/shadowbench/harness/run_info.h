#pragma once
// A run's identity, as report.json's `run` object and the results store keep it: what ran (suites
// and a hash of their files), from which source (commit, branch), on what (device, driver, Mesa, host
// and its CPU model: on lavapipe the device string is the same on every CPU, so cost series are kept
// per CPU model), when, and the run group that ties the shards of one nightly together.
#include "shadowbench/harness/engines.h"

#include <ctime>
#include <map>
#include <string>
#include <vector>

namespace sb {

struct RunInfo {
  std::string id;
  std::string group;      // the run group: the shards of one nightly share it; a lone run is its own
  std::vector<std::string> suites;
  std::string suiteHash;  // of the suite files' bytes, in the order given
  std::string start;      // ISO 8601, UTC
  std::string end;        // empty while the run goes on
  std::string commit;     // empty when unknown
  std::string branch;     // empty when unknown
  std::string host;
  std::string cpuModel;
  std::string shard = "1/1";
  EngineDevice device;
  // The machine workload's times (machine_workload.h), measured before the first scenario; the
  // store keeps them so cost series can be read as ratios to them.
  std::map<std::string, double> workloadMs;
  int exitCode = -1;            // -1 while the run goes on
  // The signal (SIGINT, SIGTERM) that stopped the run before its last scenario; 0 when none did.
  // The finished scenarios stay in the reports; the one in flight and those after it are not there.
  int interruptedBy = 0;
  double reportSeconds = 0.0;   // spent writing the report files so far (all writes before this one)

  // The group a run belongs to: its own id when none was given (a lone run is its own group).
  const std::string& groupOrId() const { return group.empty() ? id : group; }
};

std::string utcNow();              // ISO 8601 with seconds, e.g. 2026-12-13T16:55:14Z
std::string utcIso(std::time_t t);  // the same form for any time

}  // namespace sb
