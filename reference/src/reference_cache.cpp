#include "shadowbench/reference/reference_cache.h"

#include "cache_entry.h"
#include "content_hash.h"

#include "shadowbench/reference/frame_image.h"
#include "shadowbench/vocabulary/files.h"

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <memory>
#include <system_error>

namespace sb::reference {

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

std::string frameStem(uint32_t frame) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05u", frame);
  return name;
}

Json fileRecord(const fs::path& file) {
  const std::string bytes = readFileBytes(file);
  return {{"name", file.filename().string()}, {"size", bytes.size()}, {"hash", hashBytes(bytes)}};
}

std::string tmpPrefix(const std::string& key) { return ".tmp-" + key + "-"; }

// A temporary folder beside the entries, unique to this process and call.
fs::path temporaryDir(const fs::path& parent, const std::string& key) {
  static std::atomic<uint32_t> counter{0};
  return parent / (tmpPrefix(key) + std::to_string(::getpid()) + "-" + std::to_string(counter++));
}

std::string reason(int err) { return std::error_code(err, std::generic_category()).message(); }

// One process at a time works on an entry: finds it, removes it when damaged, renders and stores it.
// The rename of a whole folder already keeps a reader from seeing half an entry; the lock is for what
// a rename cannot make safe. A damaged entry is removed by path, and unlocked, a second process that
// had found it damaged too could remove the fresh entry the first had just renamed into place. A
// temporary folder of a key whose lock this process holds belongs to a writer that died, and can be
// removed. And a second run that needs the same entry waits for it instead of rendering it again.
// flock is released by the kernel when its holder dies, so a killed run leaves no stale lock. The lock
// files (<cache>/locks/<key>) stay: removing one while another process waits on it would let a third
// lock a new file of the same name beside them.
class EntryLock {
 public:
  EntryLock(const fs::path& cacheDir, const std::string& key) {
    const fs::path dir = cacheDir / "locks";
    std::error_code ec;
    fs::create_directories(dir, ec);
    mFd = ::open((dir / key).c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (mFd < 0) {
      mWhy = reason(ec ? ec.value() : errno);
      return;
    }
    while (::flock(mFd, LOCK_EX) != 0) {
      if (errno == EINTR) continue;
      mWhy = reason(errno);
      ::close(mFd);
      mFd = -1;
      return;
    }
  }
  ~EntryLock() {
    if (mFd >= 0) ::close(mFd);  // releases the lock
  }
  EntryLock(const EntryLock&) = delete;
  EntryLock& operator=(const EntryLock&) = delete;

  // False when the cache folder cannot be written: its entries can still be read.
  bool held() const { return mFd >= 0; }
  const std::string& why() const { return mWhy; }

 private:
  int mFd = -1;
  std::string mWhy;
};

// The temporaries of `key` that writers killed mid-entry left behind. Called with the key's lock held.
void removeOrphans(const fs::path& parent, const std::string& key) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(parent, ec)) {
    if (e.path().filename().string().rfind(tmpPrefix(key), 0) == 0) fs::remove_all(e.path(), ec);
  }
}

}  // namespace

ReferenceCache::ReferenceCache(fs::path dir) : mDir(std::move(dir)) {}

fs::path ReferenceCache::defaultDirectory() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  // The XDG base directory spec: a relative value is invalid and is ignored.
  if (xdg && *xdg && fs::path(xdg).is_absolute()) return fs::path(xdg) / "shadowbench";
  const char* home = std::getenv("HOME");
  if (home && *home) return fs::path(home) / ".cache" / "shadowbench";
  return fs::temp_directory_path() / "shadowbench-cache";
}

namespace {

// The valid entry in `dir`, or nullopt; a damaged one is never used, and is removed when this process
// holds the entry's lock (`lock`), to be rendered again.
std::optional<CacheEntry> validEntry(const fs::path& dir, const std::string& key, const std::vector<uint32_t>& frames,
                                     const EntryLock& lock) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return std::nullopt;
  std::optional<CacheEntry> entry = readCacheEntry(dir, key, frames);
  if (!entry && lock.held()) fs::remove_all(dir, ec);
  return entry;
}

using RenderFrameFn = std::function<ReferenceFrame(uint32_t frame, const ProgressFn& progress)>;

// The entry of `key` from the cache, or rendered frame by frame and stored.
CacheEntry findOrRender(const fs::path& cacheDir, const std::string& key, const std::string& scenarioName,
                        const std::vector<uint32_t>& frames, const ProgressFn& progress, const RenderFrameFn& renderFrame) {
  const fs::path parent = cacheDir / "reference";
  const fs::path dir = parent / key;
  const EntryLock lock(cacheDir, key);
  if (std::optional<CacheEntry> hit = validEntry(dir, key, frames, lock)) return *hit;
  // Said before any rendering: a reference that cannot be kept would be rendered for nothing.
  const std::string cannotStore = "the reference cache " + cacheDir.string() + " cannot take the reference of " + scenarioName;
  if (!lock.held()) {
    throw std::runtime_error("the reference cache " + cacheDir.string() + " cannot be written (" + lock.why() + ") and has no valid reference of " +
                             scenarioName + ": make it writable, or give another folder (--cache DIR)");
  }
  removeOrphans(parent, key);
  std::error_code made;
  fs::create_directories(parent, made);
  const fs::path tmp = temporaryDir(parent, key);
  if (!made) fs::create_directory(tmp, made);
  if (made) throw std::runtime_error(cannotStore + ": " + tmp.string() + ": " + made.message());
  try {
    Json records = Json::array();
    for (size_t i = 0; i < frames.size(); ++i) {
      ProgressFn frameProgress;
      if (progress) frameProgress = [&](double f) { progress((static_cast<double>(i) + f) / static_cast<double>(frames.size())); };
      const ReferenceFrame frame = renderFrame(frames[i], frameProgress);
      const std::string stem = frameStem(frames[i]);
      try {
        writeFrameFiles(frame, tmp / (stem + ".exr"), tmp / (stem + ".png"));
      } catch (const std::exception& e) {
        throw std::runtime_error(cannotStore + ": " + e.what());
      }
      Json record{{"frame", frames[i]}, {"time", frame.time}, {"exr", fileRecord(tmp / (stem + ".exr"))}};
      if (!frame.lights.empty()) record["png"] = fileRecord(tmp / (stem + ".png"));
      Json mean = Json::array(), max = Json::array();
      for (const LightBuffers& l : frame.lights) {
        mean.push_back(l.meanStdError);
        max.push_back(l.maxStdError);
      }
      record["mean_std_error"] = mean;
      record["max_std_error"] = max;
      records.push_back(record);
    }
    const Json manifest{{"key", key}, {"scenario", scenarioName}, {"reference_code", referenceCodeHash()},
                        {"frames", records}};
    try {
      // Last, so that a folder with a manifest has every file the manifest names.
      writeFileAtomically(tmp / kManifest, manifest.dump(2));
    } catch (const std::exception& e) {
      throw std::runtime_error(cannotStore + ": " + e.what());
    }
    std::error_code ec;
    fs::rename(tmp, dir, ec);
    if (ec) {
      // Only a writer that takes no lock (or a damaged entry this process could not remove) is in the
      // way: its entry serves when it is whole.
      std::error_code ignored;
      fs::remove_all(tmp, ignored);
      if (std::optional<CacheEntry> other = readCacheEntry(dir, key, frames)) return *other;
      throw std::runtime_error(cannotStore + ": cannot rename " + tmp.string() + " to " + dir.string() + ": " + ec.message());
    }
  } catch (...) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
    throw;
  }
  std::optional<CacheEntry> stored = readCacheEntry(dir, key, frames);
  if (!stored) throw std::runtime_error(dir.string() + ": the reference just stored does not read back");
  stored->fromCache = false;
  return *stored;
}

}  // namespace

std::optional<CacheEntry> ReferenceCache::find(const Scenario& scenario) const {
  const std::string key = referenceKey(scenario);
  const EntryLock lock(mDir, key);
  return validEntry(mDir / "reference" / key, key, referenceFrames(scenario), lock);
}

CacheEntry ReferenceCache::get(const Scenario& scenario, const RenderOptions& options, const ProgressFn& progress) const {
  if (scenario.reference.mode == ReferenceMode::Matched) {
    throw std::runtime_error("scenario " + scenario.name +
                             " has a matched reference, made from the renderer's G-buffer: run it with `shadowbench run`");
  }
  std::unique_ptr<ReferenceRenderer> renderer;  // made only on a miss: it builds the scene
  return findOrRender(mDir, referenceKey(scenario), scenario.name, referenceFrames(scenario), progress,
                      [&](uint32_t frame, const ProgressFn& p) {
                        if (!renderer) renderer = std::make_unique<ReferenceRenderer>(scenario);
                        return renderer->render(frame, options, p);
                      });
}

CacheEntry ReferenceCache::getMatched(const Scenario& scenario, uint32_t frame, const MatchedGBuffer& gbuffer,
                                      const RenderOptions& options, const ProgressFn& progress) const {
  std::unique_ptr<ReferenceRenderer> renderer;
  return getMatched(scenario, frame, gbuffer, renderer, options, progress);
}

CacheEntry ReferenceCache::getMatched(const Scenario& scenario, uint32_t frame, const MatchedGBuffer& gbuffer,
                                      std::unique_ptr<ReferenceRenderer>& renderer, const RenderOptions& options,
                                      const ProgressFn& progress) const {
  return findOrRender(mDir, matchedReferenceKey(scenario, frame, gbuffer), scenario.name, {frame}, progress,
                      [&](uint32_t k, const ProgressFn& p) {
                        if (!renderer) renderer = std::make_unique<ReferenceRenderer>(scenario);
                        return renderer->renderMatched(k, gbuffer, options, p);
                      });
}

}  // namespace sb::reference
