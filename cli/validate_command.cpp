// `shadowbench validate FILE...`: every error in the suite files, or each scenario's resolved settings.
#include "commands.h"
#include "suite_input.h"

#include "shadowbench/scene/suite_parser.h"

#include <iostream>
#include <memory>

namespace sb::cli {

namespace {

struct ValidateOptions {
  std::vector<std::string> files;
  bool quiet = false;
};

int runValidate(const ValidateOptions& o) {
  int exitCode = kExitOk;
  for (const std::string& file : o.files) {
    Diagnostics d;
    Suite suite = parseSuiteFile(file, d);
    if (!d.empty()) {
      printDiagnostics(d);
      std::cerr << file << ": " << d.items().size() << (d.items().size() == 1 ? " error\n" : " errors\n");
      exitCode = kExitBadInput;
      continue;
    }
    std::cout << file << ": ok, " << suite.scenarios.size() << (suite.scenarios.size() == 1 ? " scenario\n" : " scenarios\n");
    if (o.quiet) continue;
    for (const Scenario& s : suite.scenarios) {
      std::cout << "--- " << s.name << " (" << s.where.path << ")\n" << toJson(s).dump(2) << "\n";
    }
  }
  return exitCode;
}

}  // namespace

Command addValidateCommand(CLI::App& app) {
  auto o = std::make_shared<ValidateOptions>();
  CLI::App* sub = app.add_subcommand("validate", "Check suite files; print each scenario's resolved settings or every error");
  sub->add_option("files", o->files, "Suite files (JSON)")->required();
  sub->add_flag("-q,--quiet", o->quiet, "Print only one line per valid file");
  return {sub, [o] { return runValidate(*o); }};
}

}  // namespace sb::cli
