#pragma once
// Each subcommand registers its options on the app and returns the exit code when run.
#include <CLI/CLI.hpp>

#include <functional>

namespace sb::cli {

// Exit codes, documented in docs/exit-codes.md.
constexpr int kExitOk = 0;
constexpr int kExitGateFailed = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitScenarioError = 3;
constexpr int kExitInconclusive = 4;

struct Command {
  CLI::App* sub;
  std::function<int()> run;
};

Command addValidateCommand(CLI::App& app);
Command addReferenceCommand(CLI::App& app);
Command addRenderCommand(CLI::App& app);
Command addDevicesCommand(CLI::App& app);
Command addBlessCommand(CLI::App& app);
Command addRunCommand(CLI::App& app);
Command addCalibrateCommand(CLI::App& app);

}  // namespace sb::cli
