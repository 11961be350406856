#pragma once
// How every command reads its suite files and reports what is wrong with them: each diagnostic on
// stderr as "error: FILE: PATH: MESSAGE", never just the first.
#include "shadowbench/vocabulary/diagnostics.h"
#include "shadowbench/scene/scenario.h"

#include <optional>
#include <string>
#include <vector>

namespace sb::cli {

void printDiagnostics(const Diagnostics& d);

// The suite, or nothing after printing every error in it.
std::optional<Suite> readSuite(const std::string& file);

// Every suite, or nothing after printing the errors of all of them (not only the first bad file).
std::optional<std::vector<Suite>> readSuites(const std::vector<std::string>& files);

}  // namespace sb::cli
