#pragma once
// A full disk that a test can make without mounting anything. RLIMIT_FSIZE caps the size of every
// file this process writes; with SIGXFSZ ignored, a write past the cap fails with EFBIG instead of
// killing the process (write(2)), as a write to a full disk fails with ENOSPC. Files smaller than the
// cap are written whole, so a test picks a cap between the files it wants written and the one it
// wants to fail. The previous limit and handler are restored when the guard goes.
#include <sys/resource.h>

#include <csignal>
#include <stdexcept>

namespace sb::test {

class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    if (::getrlimit(RLIMIT_FSIZE, &mOld) != 0) throw std::runtime_error("getrlimit(RLIMIT_FSIZE) failed");
    mOldHandler = std::signal(SIGXFSZ, SIG_IGN);
    const rlimit capped{bytes, mOld.rlim_max};
    if (::setrlimit(RLIMIT_FSIZE, &capped) != 0) throw std::runtime_error("setrlimit(RLIMIT_FSIZE) failed");
  }
  ~FileSizeLimit() {
    ::setrlimit(RLIMIT_FSIZE, &mOld);
    std::signal(SIGXFSZ, mOldHandler);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

 private:
  rlimit mOld{};
  void (*mOldHandler)(int) = SIG_DFL;
};

}  // namespace sb::test
