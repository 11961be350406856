#include "shadowbench/vocabulary/files.h"

#include "shadowbench/vocabulary/diagnostics.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <fstream>
#include <sstream>
#include <system_error>

namespace sb {

namespace fs = std::filesystem;

nlohmann::ordered_json readJsonObjectFile(const fs::path& path, const char* what) {
  const std::string file = path.string();
  std::ifstream in(path);
  if (!in) throw InputError(file, "", "no such file, or it cannot be read");
  std::stringstream ss;
  ss << in.rdbuf();
  return parseJsonObject(ss.str(), file, what);
}

nlohmann::ordered_json parseJsonObject(const std::string& text, const std::string& name, const char* what) {
  nlohmann::ordered_json j;
  try {
    j = nlohmann::ordered_json::parse(text);
  } catch (const nlohmann::ordered_json::exception& e) {
    throw InputError(name, "", std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object()) throw InputError(name, "", std::string("expected ") + what + " object");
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

namespace {

// Every byte of `text` in `tmp`, or an error naming `file` with the system's reason: a stream would
// say only that it failed, and "No space left on device" or "Permission denied" is what a person
// needs to read. Some file systems report a full disk only at close, so that is checked too.
void writeAll(const fs::path& tmp, std::string_view text, const fs::path& file) {
  auto fail = [&](int err) {
    throw std::runtime_error(file.string() + ": cannot write: " + std::error_code(err, std::generic_category()).message());
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) fail(errno);
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      fail(err);
    }
    done += static_cast<size_t>(n);
  }
  if (::close(fd) != 0) fail(errno);
}

}  // namespace

void writeFileAtomically(const fs::path& file, std::string_view text) {
  writeFileAtomically(file, [&](const fs::path& tmp) { writeAll(tmp, text, file); });
}

}  // namespace sb
