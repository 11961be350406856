#pragma once
// Who, what and where a run is (harness/run_info.h), from the command line, the CI's environment,
// git and the machine.
#include "shadowbench/harness/run_info.h"

#include <string>
#include <vector>

namespace sb::cli {

struct IdentityOptions {
  std::string branch;  // --branch; empty: the CI's variables, else git
  std::string group;   // --run-group; empty: SHADOWBENCH_RUN_GROUP, the CI's pipeline id, else the run id
  std::string shard = "1/1";
};

// Everything but the device, which the renderer reports once it is open.
RunInfo runIdentity(const std::vector<std::string>& suiteFiles, const IdentityOptions& o);

std::string commandOutput(const char* cmd);  // a shell command's stdout, trailing newlines cut
std::string cpuModel();                      // /proc/cpuinfo's first "model name"
std::string hostName();

}  // namespace sb::cli
