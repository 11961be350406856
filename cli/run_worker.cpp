#include "run_worker.h"

#include "embree_workload.h"

#include "shadowbench/harness/machine_workload.h"
#include "shadowbench/reports/report_json.h"
#include "shadowbench/reports/report_read.h"
#include "shadowbench/vocabulary/exit_codes.h"

#include <sys/prctl.h>
#include <unistd.h>

#include <csignal>
#include <iostream>
#include <string>

namespace sb::cli {

namespace {

using Json = nlohmann::ordered_json;
constexpr int kAnswerFd = 3;

void answer(const Json& message) {
  const std::string text = message.dump() + "\n";
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(kAnswerFd, text.data() + done, text.size() - done);
    if (n <= 0) std::_Exit(kExitScenarioError);  // the supervisor is gone: nobody to answer
    done += static_cast<size_t>(n);
  }
}

Json deviceJson(const EngineDevice& d) {
  return {{"name", d.name}, {"driver", d.driver}, {"driver_version", d.driverVersion}, {"mesa_version", d.mesaVersion}};
}

}  // namespace

int runWorker(const EngineOptions& engineOptions, const std::vector<Suite>& suites, RunOptions o, const BaselineFactory& makeBaselines) {
  // A supervisor killed with SIGKILL cannot stop its worker: the kernel does, so no orphan keeps a
  // device (or a hang) alive.
  const pid_t parent = ::getppid();
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) return kExitScenarioError;
  std::optional<Engines> engines = makeEngines(engineOptions);
  if (!engines) return kExitScenarioError;
  answer({{"hello", {{"device", deviceJson(engines->renderer->device())}}}});
  BaselineLookup baselines;
  std::string line;
  while (std::getline(std::cin, line)) {
    const Json request = Json::parse(line);
    if (request.contains("workload")) {
      try {
        answer({{"workload_ms", measureMachineWorkload(*engines->renderer, embreeWorkloadLoop())}});
      } catch (const std::exception& e) {
        answer({{"workload_error", e.what()}});
      }
    } else if (request.contains("run")) {
      o.run = readReportJson(request.at("run"), "the supervisor's run").run;
      baselines = makeBaselines(o.run);
    } else if (request.contains("scenario")) {
      const size_t i = request.at("scenario").at(0), j = request.at("scenario").at(1);
      const ScenarioResult r = runScenario(suites.at(i), suites.at(i).scenarios.at(j), *engines->renderer, *engines->reference, baselines, o);
      answer({{"result", reportJson(o.run, {r})}});
    }
  }
  if (const std::string v = engines->renderer->validationSummary(); !v.empty()) std::cerr << v << "\n";
  return kExitOk;
}

}  // namespace sb::cli
