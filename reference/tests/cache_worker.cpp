// Another process on the same cache, for test_cache.cpp's two-runs-at-once tests. Waits for GO_FILE
// (so that the processes start their work together), then asks CACHE_DIR for the reference of
// SUITE's first scenario and reads every frame back. Prints "rendered KEY" or "cached KEY"; on an
// error prints it and exits 1.
#include "shadowbench/reference/reference_cache.h"

#include "shadowbench/image/channel_image.h"
#include "shadowbench/scene/suite_parser.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  if (argc != 4) {
    std::fprintf(stderr, "usage: cache_worker CACHE_DIR SUITE GO_FILE\n");
    return 2;
  }
  try {
    const sb::Scenario scenario = sb::loadSuite(argv[2]).scenarios.at(0);
    for (int waited = 0; !fs::exists(argv[3]); ++waited) {
      if (waited > 60000) throw std::runtime_error("no go after a minute");
      ::usleep(1000);
    }
    const sb::reference::CacheEntry entry = sb::reference::ReferenceCache(argv[1]).get(scenario, {.threads = 1});
    for (const sb::reference::FrameFiles& f : entry.frames) sb::readExr(f.exr);
    std::printf("%s %s\n", entry.fromCache ? "cached" : "rendered", entry.key.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
