#pragma once
// Each subcommand registers its options on the app and returns the exit code when run.
#include "shadowbench/vocabulary/exit_codes.h"

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace sb::cli {

struct Command {
  CLI::App* sub;
  std::function<int()> run;
};

// The arguments shadowbench was started with, after the program's name: `run` starts its worker
// processes with the same ones (run_supervisor.h).
void setCommandLine(int argc, char** argv);
const std::vector<std::string>& commandLine();

Command addValidateCommand(CLI::App& app);
Command addReferenceCommand(CLI::App& app);
Command addRenderCommand(CLI::App& app);
Command addDevicesCommand(CLI::App& app);
Command addBlessCommand(CLI::App& app);
Command addRunCommand(CLI::App& app);
Command addCalibrateCommand(CLI::App& app);
Command addStoreCommand(CLI::App& app);
Command addMergeCommand(CLI::App& app);
Command addHistoryCommand(CLI::App& app);
Command addServeCommand(CLI::App& app);
Command addUploadCommand(CLI::App& app);

}  // namespace sb::cli
