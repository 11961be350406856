#include "shadowbench/store/store_sink.h"

namespace sb::store {

void StoreSink::runBegin(const RunInfo& run) {
  mStore.beginRun(run, mRunDir);
  mRunId = run.id;
}

void StoreSink::scenarioDone(const ScenarioResult& r) {
  try {
    mStore.addScenario(mRunId, r);
  } catch (const std::exception& e) {
    mErrors.push_back(e.what());
  }
}

void StoreSink::runFinish(const RunInfo& run) {
  if (!mErrors.empty()) return;  // incomplete: a run with scenarios missing is no baseline
  if (run.interruptedBy != 0) return;  // the same for one a signal stopped
  try {
    mStore.finishRun(run);
    mFindings = mStore.analyseRun(run.id, mAnalysis);
  } catch (const std::exception& e) {
    mErrors.push_back(e.what());
  }
}

}  // namespace sb::store
