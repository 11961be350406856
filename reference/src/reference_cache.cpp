#include "shadowbench/reference/reference_cache.h"

#include "cache_entry.h"
#include "content_hash.h"

#include "shadowbench/reference/frame_image.h"

#include <nlohmann/json.hpp>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <memory>
#include <unistd.h>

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

void writeText(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw std::runtime_error(file.string() + ": cannot write");
}

// A temporary folder beside the entries, unique to this process and call.
fs::path temporaryDir(const fs::path& parent, const std::string& key) {
  static std::atomic<uint32_t> counter{0};
  return parent / (".tmp-" + key + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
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

using RenderFrameFn = std::function<ReferenceFrame(uint32_t frame, const ProgressFn& progress)>;

// The entry of `key` from the cache, or rendered frame by frame and stored.
CacheEntry findOrRender(const fs::path& cacheDir, const std::string& key, const std::string& scenarioName,
                        const std::vector<uint32_t>& frames, const ProgressFn& progress, const RenderFrameFn& renderFrame) {
  const fs::path parent = cacheDir / "reference";
  if (std::optional<CacheEntry> hit = validCacheEntry(parent / key, key, frames)) return *hit;
  fs::create_directories(parent);
  const fs::path tmp = temporaryDir(parent, key);
  fs::create_directories(tmp);
  try {
    Json records = Json::array();
    for (size_t i = 0; i < frames.size(); ++i) {
      ProgressFn frameProgress;
      if (progress) frameProgress = [&](double f) { progress((static_cast<double>(i) + f) / static_cast<double>(frames.size())); };
      const ReferenceFrame frame = renderFrame(frames[i], frameProgress);
      const std::string stem = frameStem(frames[i]);
      writeFrameFiles(frame, tmp / (stem + ".exr"), tmp / (stem + ".png"));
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
    writeText(tmp / kManifest, manifest.dump(2));
    const fs::path dir = parent / key;
    std::error_code ec;
    fs::rename(tmp, dir, ec);
    if (ec) fs::remove_all(tmp, ec);  // another process stored the same entry first
  } catch (...) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
    throw;
  }
  std::optional<CacheEntry> stored = readCacheEntry(parent / key, key, frames);
  if (!stored) throw std::runtime_error((parent / key).string() + ": the reference just stored does not read back");
  stored->fromCache = false;
  return *stored;
}

}  // namespace

std::optional<CacheEntry> ReferenceCache::find(const Scenario& scenario) const {
  const std::string key = referenceKey(scenario);
  return validCacheEntry(mDir / "reference" / key, key, referenceFrames(scenario));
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
