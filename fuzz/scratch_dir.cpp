#include "scratch_dir.h"

#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

namespace sb::fuzz {

namespace fs = std::filesystem;

const fs::path& scratchDir() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("shadowbench-fuzz-" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(scratchDir(), ec);
    });
    return d;
  }();
  return dir;
}

fs::path writeScratchFile(const fs::path& relative, std::string_view bytes) {
  const fs::path file = scratchDir() / relative;
  fs::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  // Not an input error: the fuzzer's own machinery failed, and every later result would be wrong.
  if (!out) throw std::runtime_error(file.string() + ": cannot write the fuzz input");
  return file;
}

}  // namespace sb::fuzz
