#include "run_supervisor.h"

#include "worker_process.h"

#include "shadowbench/reports/report_json.h"
#include "shadowbench/reports/report_read.h"
#include "shadowbench/vocabulary/exit_codes.h"

#include <chrono>
#include <cmath>
#include <csignal>
#include <iostream>

namespace sb::cli {

namespace {

using Json = nlohmann::ordered_json;
using SteadyClock = std::chrono::steady_clock;

// Opening a device and the reference takes a second or two; a driver that hangs while doing it
// must not hold the run forever either.
constexpr std::chrono::seconds kStartLimit{300};

// The worker checks time_limit_s itself between frames and reports a scenario past it as an error
// with its own reason; the watchdog is for the call that never comes back, so it waits a little longer.
SteadyClock::duration watchdogLimit(double timeLimitS) {
  return std::chrono::duration_cast<SteadyClock::duration>(std::chrono::duration<double>(timeLimitS * 1.1 + 10.0));
}

std::string withOutput(std::string what, const WorkerProcess& w) {
  const std::string out = w.lastOutput();
  return out.empty() ? what + " (it printed nothing)" : what + "; its last output:\n" + out;
}

ScenarioResult errorResult(const Suite& suite, const Scenario& s, std::string error, double seconds) {
  ScenarioResult r = resultOf(suite, s);
  r.status = Status::Error;
  r.error = std::move(error);
  r.seconds = seconds;
  return r;
}

}  // namespace

Supervisor::Supervisor(std::vector<std::string> workerArgv) : mArgv(std::move(workerArgv)) {}
Supervisor::~Supervisor() = default;

std::optional<EngineDevice> Supervisor::launch(std::string& why, std::optional<int>& exitStatus) {
  mWorker.reset();
  try {
    mWorker = std::make_unique<WorkerProcess>(mArgv);
  } catch (const std::exception& e) {
    why = e.what();
    return std::nullopt;
  }
  const WorkerEvent hello = mWorker->next(SteadyClock::now() + kStartLimit);
  if (hello.kind == WorkerEvent::Kind::Answer) {
    try {
      const Json d = Json::parse(hello.answer).at("hello").at("device");
      // A worker that dies after this is found by the next request's answer.
      if (!mRunReport.empty()) mWorker->send(mRunReport);
      return EngineDevice{d.at("name"), d.at("driver"), d.at("driver_version"), d.at("mesa_version")};
    } catch (const std::exception& e) {
      why = withOutput(std::string("the worker's greeting could not be read: ") + e.what(), *mWorker);
    }
  } else if (hello.kind == WorkerEvent::Kind::Exited) {
    exitStatus = hello.status;
    why = withOutput("the worker " + describeExit(hello.status) + " before its engines opened", *mWorker);
  } else if (hello.kind == WorkerEvent::Kind::TimedOut) {
    mWorker->kill();
    why = withOutput("the worker did not open its engines within " + std::to_string(kStartLimit.count()) + " s and was killed", *mWorker);
  } else {
    mInterruptedBy = hello.signal;
    why = "interrupted";
  }
  mWorker.reset();
  return std::nullopt;
}

std::optional<EngineDevice> Supervisor::start(int& exitCode) {
  std::string why;
  std::optional<int> status;
  std::optional<EngineDevice> device = launch(why, status);
  if (device) return device;
  if (mInterruptedBy != 0) {
    exitCode = interruptedExitCode(mInterruptedBy);
  } else if (status && WIFEXITED(*status) && WEXITSTATUS(*status) != 0) {
    // It printed its reason (no device with ray tracing, say) and exited with the code for it.
    exitCode = WEXITSTATUS(*status);
  } else {
    std::cerr << "error: the renderer's " << why << "\n";
    exitCode = kExitScenarioError;
  }
  return std::nullopt;
}

std::map<std::string, double> Supervisor::workload(std::string& error) {
  std::map<std::string, double> out;
  if (!mWorker || !mWorker->send(Json{{"workload", true}}.dump())) {
    error = "the worker is gone";
    return out;
  }
  const WorkerEvent e = mWorker->next(SteadyClock::now() + kStartLimit);
  if (e.kind == WorkerEvent::Kind::Answer) {
    const Json a = Json::parse(e.answer);
    if (a.contains("workload_error")) error = a.at("workload_error").get<std::string>();
    else out = a.at("workload_ms").get<std::map<std::string, double>>();
  } else {
    if (e.kind == WorkerEvent::Kind::Interrupted) mInterruptedBy = e.signal;
    error = e.kind == WorkerEvent::Kind::Exited ? withOutput("the worker " + describeExit(e.status), *mWorker) : "no answer";
    mWorker.reset();  // the next scenario gets a new one
  }
  return out;
}

ScenarioResult Supervisor::runOne(const Suite& suite, size_t i, size_t j) {
  const Scenario& s = suite.scenarios[j];
  const auto start = SteadyClock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(SteadyClock::now() - start).count(); };
  if (!mWorker) {
    std::string why;
    std::optional<int> status;
    if (!launch(why, status)) return errorResult(suite, s, "a new worker for this scenario could not start: " + why, elapsed());
  }
  mWorker->send(Json{{"scenario", {i, j}}}.dump());  // one that died since its last answer: next() says how
  const WorkerEvent e = mWorker->next(start + watchdogLimit(s.timeLimitS));
  switch (e.kind) {
    case WorkerEvent::Kind::Answer: {
      std::string what;
      try {
        std::vector<ScenarioResult> got = readReportJson(Json::parse(e.answer).at("result"), "the worker's result of " + s.name).scenarios;
        if (got.size() == 1) return std::move(got.front());
        what = "the worker's answer held " + std::to_string(got.size()) + " scenarios";
      } catch (const std::exception& x) {
        what = std::string("the worker's answer could not be read: ") + x.what();
      }
      mWorker.reset();
      return errorResult(suite, s, what, elapsed());
    }
    case WorkerEvent::Kind::Exited: {
      std::string what = "the renderer's worker process " + describeExit(e.status) + " while running this scenario";
      what = withOutput(std::move(what), *mWorker);
      mWorker.reset();
      return errorResult(suite, s, what, elapsed());
    }
    case WorkerEvent::Kind::TimedOut: {
      mWorker->kill();
      char limit[64];
      std::snprintf(limit, sizeof limit, "%.0f s", std::chrono::duration<double>(watchdogLimit(s.timeLimitS)).count());
      std::string what = "no result within " + std::string(limit) + " (time_limit_s " + std::to_string(static_cast<long>(s.timeLimitS)) +
                         " and a grace): the worker was killed, hung in the renderer, the driver or the reference";
      what = withOutput(std::move(what), *mWorker);
      mWorker.reset();
      return errorResult(suite, s, what, elapsed());
    }
    case WorkerEvent::Kind::Interrupted: break;
  }
  mInterruptedBy = e.signal;
  mWorker->kill();
  mWorker.reset();
  return errorResult(suite, s, "interrupted", elapsed());
}

RunSummary Supervisor::run(const std::vector<Suite>& suites, const RunOptions& o, ResultSink& sink) {
  RunSummary summary;
  RunInfo run = o.run;
  mRunReport = Json{{"run", reportJson(run, {})}}.dump();
  if (mWorker && !mWorker->send(mRunReport)) mWorker.reset();
  sink.runBegin(run);
  for (auto [i, j] : selectScenarios(suites, o)) {
    if (mInterruptedBy == 0) mInterruptedBy = InterruptGuard::caught();
    if (mInterruptedBy != 0) break;
    ScenarioResult r = runOne(suites[i], i, j);
    // The scenario a signal cut short has no result: it is left out, not recorded as an error.
    if (mInterruptedBy != 0) break;
    sink.scenarioDone(r);
    summary.results.push_back(std::move(r));
  }
  if (mWorker) mWorker->finish(std::chrono::seconds(30));
  mWorker.reset();
  run.end = utcNow();
  run.interruptedBy = mInterruptedBy;
  summary.exitCode = run.exitCode = runExitCode(run, summary.results);
  sink.runFinish(run);
  return summary;
}

}  // namespace sb::cli
