#pragma once
// Rendered references kept on disk by content: the key hashes everything that changes the result
// (the scenario's resolution, camera, lights, geometry with its parameters, reference settings and
// frame times; the bytes of every asset file the scene reads; the hash of the reference's code,
// referenceCodeHash; in matched mode the frame, the renderer's normal offset and the bytes of the
// renderer's G-buffer, one entry per frame). An entry is a folder
// named by the key holding each frame's EXR and PNG and a manifest with every file's size and
// content hash. An entry that does not match its manifest (truncated, corrupted, missing files) is
// removed and rendered again, never used. Entries are written to a temporary folder and renamed into
// place, so a reader never sees half an entry, and a writer that fails (a full disk) or is killed
// leaves none. One process at a time works on an entry (an flock on <cache>/locks/<key>): a second
// run that needs it waits and reads it, and a temporary folder of a key whose lock is held is a dead
// writer's, removed. A cache folder that cannot be written still serves its entries; a missing one
// is then an error, said before anything renders.
#include "shadowbench/reference/reference.h"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sb::reference {

struct FrameFiles {
  uint32_t frame = 0;
  std::filesystem::path exr;
  std::filesystem::path png;  // empty for a scenario with no lights
  std::vector<float> meanStdError;  // per light
  std::vector<float> maxStdError;
};

struct CacheEntry {
  std::string key;
  std::filesystem::path dir;
  std::vector<FrameFiles> frames;  // in the order of referenceFrames(scenario)
  bool fromCache = false;          // false when this call rendered it
};

// The hex key of a scenario's reference. Throws InputError when an asset cannot be read.
std::string referenceKey(const Scenario& scenario);
// Matched mode's key of one frame: referenceKey, the frame, renderer.normal_offset and a hash of
// every byte of the G-buffer.
std::string matchedReferenceKey(const Scenario& scenario, uint32_t frame, const MatchedGBuffer& gbuffer);

class ReferenceCache {
 public:
  explicit ReferenceCache(std::filesystem::path dir);
  // $XDG_CACHE_HOME/shadowbench, else ~/.cache/shadowbench.
  static std::filesystem::path defaultDirectory();

  const std::filesystem::path& dir() const { return mDir; }
  // A valid entry, or nullopt (an invalid one is removed first, where the cache can be written).
  std::optional<CacheEntry> find(const Scenario& scenario) const;
  // The cached entry, or renders it (progress covers the whole scenario) and stores it. Waits while
  // another process works on the same entry. Throws std::runtime_error naming the cache folder when
  // the entry cannot be stored (not writable, a full disk); nothing of it is left behind then.
  // Independent mode only (a matched scenario throws: it needs the renderer's G-buffer).
  CacheEntry get(const Scenario& scenario, const RenderOptions& options = {}, const ProgressFn& progress = {}) const;
  // Matched mode: the entry of one frame from the renderer's G-buffer of that frame.
  CacheEntry getMatched(const Scenario& scenario, uint32_t frame, const MatchedGBuffer& gbuffer,
                        const RenderOptions& options = {}, const ProgressFn& progress = {}) const;
  // The same, keeping the scenario's scene (assets loaded, Embree BVH built) in `renderer` between
  // calls: empty, it is made at the first frame that is not cached, then reused. A matched run asks
  // for every frame, and building Sponza again for each took longer than its shadow rays.
  CacheEntry getMatched(const Scenario& scenario, uint32_t frame, const MatchedGBuffer& gbuffer,
                        std::unique_ptr<ReferenceRenderer>& renderer, const RenderOptions& options = {},
                        const ProgressFn& progress = {}) const;

 private:
  std::filesystem::path mDir;
};

}  // namespace sb::reference
