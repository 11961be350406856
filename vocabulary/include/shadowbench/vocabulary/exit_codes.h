#pragma once
// The command line's exit codes (docs/exit-codes.md); the runner computes a run's code, the commands
// return it.
namespace sb {

enum ExitCode : int {
  kExitOk = 0,
  kExitGateFailed = 1,     // a gate failed, or a control passed
  kExitBadInput = 2,       // a malformed suite, a missing file or asset, an unknown option
  kExitScenarioError = 3,  // a scenario errored and none failed
  kExitInconclusive = 4,   // only inconclusive results remained after the reruns
  kExitStoreError = 5,     // the results store could not be opened or written; the report files are whole
  kExitSignalBase = 128,   // a run SIGINT or SIGTERM stopped: 128 + the signal's number, as a shell says it
};

}  // namespace sb
