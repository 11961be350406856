#pragma once
// The results store as a sink of the runner, beside the report files: the run is recorded incomplete
// when it begins, each scenario in its own transaction as it finishes, and the run marked complete
// at the end. A scenario the store cannot take (the database gone) is reported and the run goes on:
// the report files keep every result, and the run stays incomplete in the store, so a history never
// counts a run with scenarios missing. Once complete, the run's series are analysed (docs/history.md)
// and what that found is kept for the caller to print.
#include "shadowbench/harness/runner.h"
#include "shadowbench/store/store.h"

#include <string>
#include <vector>

namespace sb::store {

class StoreSink : public ResultSink {
 public:
  StoreSink(Store& store, std::string runDir, AnalysisOptions analysis = {})
      : mStore(store), mRunDir(std::move(runDir)), mAnalysis(analysis) {}
  void runBegin(const RunInfo& run) override;  // StoreError when the run cannot be recorded
  void scenarioDone(const ScenarioResult& r) override;
  void runFinish(const RunInfo& run) override;
  // What the store could not take, one line each; empty when every write succeeded.
  const std::vector<std::string>& errors() const { return mErrors; }
  // What the history analysis found when the run was complete.
  const std::vector<Finding>& findings() const { return mFindings; }

 private:
  Store& mStore;
  std::string mRunDir;
  std::string mRunId;
  AnalysisOptions mAnalysis;
  std::vector<std::string> mErrors;
  std::vector<Finding> mFindings;
};

}  // namespace sb::store
