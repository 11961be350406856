#include "suite_input.h"

#include "shadowbench/scene/suite_parser.h"

#include <iostream>

namespace sb::cli {

void printDiagnostics(const Diagnostics& d) {
  for (const Diagnostic& item : d.items()) std::cerr << "error: " << item.str() << "\n";
}

std::optional<Suite> readSuite(const std::string& file) {
  Diagnostics d;
  Suite suite = parseSuiteFile(file, d);
  if (!d.empty()) {
    printDiagnostics(d);
    return std::nullopt;
  }
  return suite;
}

std::optional<std::vector<Suite>> readSuites(const std::vector<std::string>& files) {
  std::vector<Suite> suites;
  bool bad = false;
  for (const std::string& file : files) {
    std::optional<Suite> s = readSuite(file);
    bad |= !s;
    if (s) suites.push_back(std::move(*s));
  }
  if (bad) return std::nullopt;
  return suites;
}

}  // namespace sb::cli
