#include "shadowbench/vocabulary/files.h"

#include "shadowbench/vocabulary/diagnostics.h"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <sstream>

namespace sb {

namespace fs = std::filesystem;

nlohmann::ordered_json readJsonObjectFile(const fs::path& path, const char* what) {
  const std::string file = path.string();
  std::ifstream in(path);
  if (!in) throw InputError(file, "", "no such file, or it cannot be read");
  std::stringstream ss;
  ss << in.rdbuf();
  nlohmann::ordered_json j;
  try {
    j = nlohmann::ordered_json::parse(ss.str());
  } catch (const nlohmann::ordered_json::exception& e) {
    throw InputError(file, "", std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object()) throw InputError(file, "", std::string("expected ") + what + " object");
  return j;
}

void writeFileAtomically(const fs::path& file, const std::function<void(const fs::path&)>& write) {
  // The process id keeps shards on one machine apart, the counter the threads of one process.
  static std::atomic<uint32_t> counter{0};
  fs::path tmp = file;
  tmp += ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  try {
    write(tmp);
    fs::rename(tmp, file);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

void writeFileAtomically(const fs::path& file, std::string_view text) {
  writeFileAtomically(file, [&](const fs::path& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error(file.string() + ": cannot write");
  });
}

}  // namespace sb
