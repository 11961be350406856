#include "shadowbench/vocabulary/diagnostics.h"

namespace sb {

std::string Diagnostic::str() const {
  std::string s = file;
  if (!path.empty()) s += ": " + path;
  return s + ": " + message;
}

void Diagnostics::error(std::string file, std::string path, std::string message) {
  // Defaults are read once per scenario; their mistakes are reported once.
  for (const Diagnostic& d : mItems)
    if (d.file == file && d.path == path && d.message == message) return;
  mItems.push_back({std::move(file), std::move(path), std::move(message)});
}

std::string Diagnostics::str() const {
  std::string s;
  for (const Diagnostic& d : mItems) s += d.str() + "\n";
  return s;
}

static std::string firstLine(const Diagnostics& d) {
  return d.empty() ? std::string("invalid input") : d.items().front().str();
}

InputError::InputError(Diagnostics d) : std::runtime_error(firstLine(d)), mDiagnostics(std::move(d)) {}

InputError::InputError(std::string file, std::string path, std::string message)
    : InputError([&] {
        Diagnostics d;
        d.error(std::move(file), std::move(path), std::move(message));
        return d;
      }()) {}

}  // namespace sb
