// `shadowbench validate FILE...`: every error in the suite files and the assets they load, or each
// scenario's resolved settings.
#include "commands.h"
#include "suite_input.h"

#include "shadowbench/scene/build_scene.h"
#include "shadowbench/scene/suite_parser.h"

#include <iostream>
#include <memory>
#include <set>

namespace sb::cli {

namespace {

// Every geometry item of every scenario and control built as `run` builds it, without a device, so
// what only loading finds (glTF accessors and buffer views, images, textures) fails here too and not
// as a scenario error of run. An item written the same in several scenarios (a suite's Sponza) is
// loaded once.
void checkScenes(const Suite& suite, Diagnostics& d) {
  std::set<std::string> built;
  auto check = [&](const Scenario& s) {
    const nlohmann::ordered_json items = toJson(s)["geometry"];
    for (size_t i = 0; i < s.geometry.size() && i < items.size(); ++i) {
      if (!built.insert(items[i].dump()).second) continue;
      Scenario one;
      one.geometry = {s.geometry[i]};
      try {
        buildScene(one);
      } catch (const InputError& e) {
        for (const Diagnostic& item : e.diagnostics().items()) d.error(item.file, item.path, item.message);
      } catch (const std::exception& e) {
        d.error(s.geometry[i].where.file, s.geometry[i].where.path, e.what());
      }
    }
  };
  for (const Scenario& s : suite.scenarios) {
    check(s);
    for (const ControlSpec& c : s.knownBad) check(*c.scenario);
  }
}

struct ValidateOptions {
  std::vector<std::string> files;
  bool quiet = false;
};

int runValidate(const ValidateOptions& o) {
  int exitCode = kExitOk;
  for (const std::string& file : o.files) {
    Diagnostics d;
    Suite suite = parseSuiteFile(file, d);
    if (d.empty()) checkScenes(suite, d);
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
