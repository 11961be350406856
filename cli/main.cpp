// shadowbench: the command line over the scene model, renderers, harness and reports.
#include "commands.h"

#include "shadowbench/harness/allocator.h"
#include "shadowbench/reference/reference.h"
#include "shadowbench/vocabulary/diagnostics.h"

#include <csignal>
#include <iostream>
#include <vector>

namespace sb::cli {

namespace {
std::vector<std::string>& storedCommandLine() {
  static std::vector<std::string> args;
  return args;
}
}  // namespace

void setCommandLine(int argc, char** argv) { storedCommandLine().assign(argv + 1, argv + argc); }
const std::vector<std::string>& commandLine() { return storedCommandLine(); }

}  // namespace sb::cli

int main(int argc, char** argv) {
  // A file past the size limit (ulimit -f) then fails its write with EFBIG, reported like a full disk,
  // instead of the signal ending the process with the results unsaid (as PostgreSQL does).
  std::signal(SIGXFSZ, SIG_IGN);
  sb::keepFreedMemory();
  CLI::App app{"shadowbench: a test harness for real-time ray-traced shadows"};
  // The reference's code hash says which reference cache entries this build can use (reference.h).
  app.set_version_flag("--version", std::string("shadowbench ") + SHADOWBENCH_VERSION + "\nreference code " +
                                        std::string(sb::reference::referenceCodeHash()));
  sb::cli::setCommandLine(argc, argv);
  app.require_subcommand(1);
  std::vector<sb::cli::Command> commands;
  commands.push_back(sb::cli::addValidateCommand(app));
  commands.push_back(sb::cli::addRunCommand(app));
  commands.push_back(sb::cli::addReferenceCommand(app));
  commands.push_back(sb::cli::addRenderCommand(app));
  commands.push_back(sb::cli::addDevicesCommand(app));
  commands.push_back(sb::cli::addBlessCommand(app));
  commands.push_back(sb::cli::addCalibrateCommand(app));
  commands.push_back(sb::cli::addStoreCommand(app));
  commands.push_back(sb::cli::addMergeCommand(app));
  commands.push_back(sb::cli::addHistoryCommand(app));
  commands.push_back(sb::cli::addServeCommand(app));
  commands.push_back(sb::cli::addUploadCommand(app));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    // CLI11 exits 0 for --help and --version; any other usage error is bad input.
    return code == 0 ? 0 : sb::kExitBadInput;
  }
  for (const sb::cli::Command& c : commands) {
    if (!c.sub->parsed()) continue;
    // The commands handle their own errors; this is for a file they could not write (a full disk, a
    // folder without write rights) and nothing else caught, which would end in std::terminate.
    try {
      return c.run();
    } catch (const sb::InputError& e) {
      std::cerr << "error: " << e.diagnostics().str() << "\n";
      return sb::kExitBadInput;
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << "\n";
      return sb::kExitScenarioError;
    }
  }
  return sb::kExitBadInput;
}
