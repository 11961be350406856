#pragma once
// Errors found in input files. Every diagnostic names the file and the field (a JSON path such as
// `scenarios[2].lights[0].radius`), so a user can go straight to what is wrong.
#include <stdexcept>
#include <string>
#include <vector>

namespace sb {

struct Diagnostic {
  std::string file;     // as the user named it
  std::string path;     // JSON path of the field, empty for the whole file
  std::string message;  // what was expected, and what was found

  std::string str() const;  // "FILE: PATH: MESSAGE"
};

class Diagnostics {
 public:
  void error(std::string file, std::string path, std::string message);
  bool empty() const { return mItems.empty(); }
  const std::vector<Diagnostic>& items() const { return mItems; }
  std::string str() const;  // one diagnostic per line

 private:
  std::vector<Diagnostic> mItems;
};

// Thrown where input cannot be used; carries every diagnostic found.
class InputError : public std::runtime_error {
 public:
  explicit InputError(Diagnostics d);
  InputError(std::string file, std::string path, std::string message);
  const Diagnostics& diagnostics() const { return mDiagnostics; }

 private:
  Diagnostics mDiagnostics;
};

}  // namespace sb
