#include "store_options.h"

#include <cmath>
#include <cstdlib>
#include <iostream>

namespace sb::cli {

std::string storeUri(const std::string& flag) {
  if (!flag.empty()) return flag;
  const char* v = std::getenv("SHADOWBENCH_STORE");
  return v ? v : "";
}

bool openNamedStore(const std::string& flag, std::unique_ptr<store::Store>& out) {
  std::string uri = storeUri(flag);
  if (uri.empty()) return true;
  try {
    out = store::Store::open(uri);
    return true;
  } catch (const std::exception& e) {
    std::cerr << "error: --store: " << e.what() << "\n";
    return false;
  }
}

std::string newFindingLine(const store::Finding& f) {
  return std::string("history: new ") + toString(f.kind) + " in " + f.key.suite + "/" + f.key.scenario + " " + f.series +
         (f.kind == store::FindingKind::Step ? " at run " + f.runId : " since run " + f.runId) +
         (f.relative ? " (" + std::to_string(static_cast<int>(std::lround(*f.relative * 100))) + "%)" : "");
}

}  // namespace sb::cli
