#pragma once
// The results store as the commands take it: --store, else SHADOWBENCH_STORE.
#include "shadowbench/store/store.h"

#include <memory>
#include <string>

namespace sb::cli {

// --store, else SHADOWBENCH_STORE; empty when neither names a store.
std::string storeUri(const std::string& flag);

// Opens the store the flag or the environment names, into `out` (left empty when none is named).
// False, with the error printed, when it cannot be opened or is newer than this build: the command
// then stops with kExitStoreError before it changes anything.
bool openNamedStore(const std::string& flag, std::unique_ptr<store::Store>& out);

// "history: new step in SUITE/SCENARIO SERIES at run R (+20%)": how a recording command says what
// its run's analysis found first.
std::string newFindingLine(const store::Finding& f);

}  // namespace sb::cli
