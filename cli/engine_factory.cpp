// Adapters from the runner's engine interfaces to the Vulkan renderer and the Embree reference.
#include "engine_factory.h"

#include "shadowbench/reference/reference_cache.h"
#include "shadowbench/renderer/renderer.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <iostream>
#include <map>
#include <optional>
#include <stdexcept>
#include <thread>

namespace sb::cli {

VulkanEngine::VulkanEngine(const EngineOptions& o) : mRenderer(RendererOptions{o.device, false}) {}

EngineDevice VulkanEngine::device() const {
  const DeviceInfo& d = mRenderer.device();
  return {d.name, d.driverName, d.driverVersion, d.mesaVersion};
}

std::string VulkanEngine::validationSummary() const {
  const ValidationCounts v = mRenderer.validation();
  if (!v.enabled) return {};
  std::string s = "validation layer: " + std::to_string(v.errors) + " errors, " + std::to_string(v.warnings) + " warnings";
  for (const std::string& m : v.messages) s += "\n  " + m;
  return s;
}

void VulkanEngine::begin(const Scenario& scenario, const Scene& scene) {
  mScenario = &scenario;
  mScene = &scene;
}

std::map<std::string, double> VulkanEngine::renderForTiming(uint32_t frame) {
  return mRenderer.renderFrame(*mScenario, *mScene, frame).passMs;
}

RenderedFrame VulkanEngine::render(uint32_t frame) {
  FrameResult f = mRenderer.renderFrame(*mScenario, *mScene, frame);
  RenderedFrame out;
  out.buffers = frameChannels(f);
  out.passMs = f.passMs;
  const FrameCounters& c = f.counters;
  out.counters["rays_cast"] = static_cast<double>(c.raysTraced);
  out.counters["as_build_ms"] = c.blasBuildMs + c.tlasBuildMs;
  out.counters["as_bytes"] = static_cast<double>(c.blasBytes + c.tlasBytes);
  out.counters["blas_bytes"] = static_cast<double>(c.blasBytes);
  out.counters["tlas_bytes"] = static_cast<double>(c.tlasBytes);
  out.counters["scratch_bytes"] = static_cast<double>(c.scratchBytes);
  out.counters["triangles"] = static_cast<double>(c.triangles);
  out.counters["blas_built"] = static_cast<double>(c.blasBuilt);
  out.counters["blas_refit"] = static_cast<double>(c.blasRefit);
  uint64_t retraced = 0;
  for (const LightCounters& l : c.lights) retraced += l.raysRetraced;
  out.counters["rays_retraced"] = static_cast<double>(retraced);
  for (size_t i = 0; i < c.lights.size(); ++i) {
    const std::string light = ".light" + std::to_string(i);
    out.counters["rays_cast" + light] = static_cast<double>(c.lights[i].raysTraced);
    out.counters["samples_below_horizon" + light] = static_cast<double>(c.lights[i].samplesBelowHorizon);
    const uint64_t skipped[] = {c.lights[i].skippedFacesAway, c.lights[i].skippedOutOfRange, c.lights[i].skippedOutsideCone};
    for (size_t r = 0; r < std::size(kSkipReasons); ++r)
      out.counters[skipCounterName(kSkipReasons[r].name, i)] = static_cast<double>(skipped[r]);
  }
  return out;
}

namespace {

// Independent mode renders (or finds in the cache) all of a scenario's reference frames on first use,
// then hands out one frame at a time from the cached EXRs. Matched mode renders (or finds) one frame at
// a time, keyed by the renderer's G-buffer of that frame.
class EmbreeEngine : public ReferenceEngine {
 public:
  explicit EmbreeEngine(const EngineOptions& o)
      : mCache(o.cache.empty() ? reference::ReferenceCache::defaultDirectory() : std::filesystem::path(o.cache)) {}

  ReferenceFrame reference(const Scenario& scenario, const Scene&, uint32_t frame) override {
    std::string key = reference::referenceKey(scenario);
    auto it = mEntries.find(key);
    if (it == mEntries.end()) it = mEntries.emplace(key, mCache.get(scenario)).first;
    // A scenario's controls, seed offsets and curves ask for the same frames again, one after the
    // other: the latest key's decoded frames are kept, so each EXR is read once per scenario, all of
    // them at its first frame.
    if (key != mDecodedKey) {
      mDecoded.clear(), mDecodedKey.clear();
      decodeAll(it->second);
      mDecodedKey = key;
    }
    if (auto d = mDecoded.find(frame); d != mDecoded.end()) return d->second;
    throw std::runtime_error("the reference of " + scenario.name + " has no frame " + std::to_string(frame));
  }

  ReferenceFrame matchedReference(const Scenario& scenario, const Scene&, uint32_t frame,
                                  const ChannelImage& rendered) override {
    reference::MatchedGBuffer g{rendered.width, rendered.height, rendered.at(kCoverageChannel), rendered.at(kDepthChannel),
                                vectorChannels(rendered, VectorChannel::Position), vectorChannels(rendered, VectorChannel::Normal)};
    // One scene for all of a scenario's frames; only the latest scenario's is kept (they run in turn).
    const std::string key = reference::referenceKey(scenario);
    if (key != mRendererKey) mRenderer.reset(), mRendererKey = key;
    const reference::CacheEntry entry = mCache.getMatched(scenario, frame, g, mRenderer);
    return {readExr(entry.frames.at(0).exr), entry.fromCache};
  }

 private:
  // Every frame of the entry at once, one file per core: OpenEXR's own threads share out a file's ZIP
  // blocks, but not the opening, header checks and copies around them. The first error (by frame)
  // is the one thrown.
  void decodeAll(const reference::CacheEntry& entry) {
    const size_t n = entry.frames.size();
    std::vector<std::optional<ChannelImage>> images(n);
    std::vector<std::exception_ptr> errors(n);
    std::atomic<size_t> next{0};
    auto work = [&] {
      for (size_t i; (i = next++) < n;) {
        try {
          images[i] = readExr(entry.frames[i].exr);
        } catch (...) {
          errors[i] = std::current_exception();
        }
      }
    };
    std::vector<std::thread> helpers;
    for (unsigned t = 1; t < std::min<size_t>(std::max(1u, std::thread::hardware_concurrency()), n); ++t) helpers.emplace_back(work);
    work();
    for (std::thread& t : helpers) t.join();
    for (const std::exception_ptr& e : errors)
      if (e) std::rethrow_exception(e);
    for (size_t i = 0; i < n; ++i) mDecoded.emplace(entry.frames[i].frame, ReferenceFrame{std::move(*images[i]), entry.fromCache});
  }

  reference::ReferenceCache mCache;
  std::map<std::string, reference::CacheEntry> mEntries;
  std::string mDecodedKey;
  std::map<uint32_t, ReferenceFrame> mDecoded;
  std::string mRendererKey;
  std::unique_ptr<reference::ReferenceRenderer> mRenderer;
};

}  // namespace

ChannelImage frameChannels(const FrameResult& f) {
  ChannelImage img(f.width, f.height);
  for (size_t i = 0; i < f.lights.size(); ++i) {
    img.add(channelName(LightChannel::Visibility, i)) = f.lights[i].visibility;
    img.add(channelName(LightChannel::HitT, i)) = f.lights[i].hitT;
    img.add(channelName(LightChannel::Rays, i)) = f.lights[i].rays;
    if (!f.lights[i].denoised.empty()) img.add(channelName(LightChannel::Denoised, i)) = f.lights[i].denoised;
    if (!f.lights[i].shadowmap.empty()) img.add(channelName(LightChannel::Shadowmap, i)) = f.lights[i].shadowmap;
    if (!f.lights[i].raytraced.empty()) img.add(channelName(LightChannel::Raytraced, i)) = f.lights[i].raytraced;
  }
  img.add(std::string(kCoverageChannel)) = f.coverage;
  img.add(std::string(kDepthChannel)) = f.depth;
  addVectorChannels(img, VectorChannel::Normal, f.normal);
  // Where the shadow rays started (before the offset): matched mode's reference starts there too.
  addVectorChannels(img, VectorChannel::Position, f.position);
  // Both added before either is held: add() may move the channels it already holds.
  img.add(channelName(VectorChannel::Motion, 0));
  img.add(channelName(VectorChannel::Motion, 1));
  std::vector<float>& mx = img.at(channelName(VectorChannel::Motion, 0));
  std::vector<float>& my = img.at(channelName(VectorChannel::Motion, 1));
  for (size_t p = 0; p < f.motion.size(); ++p) {
    mx[p] = f.motion[p].x;
    my[p] = f.motion[p].y;
  }
  return img;
}

std::unique_ptr<RendererEngine> makeRendererEngine(const EngineOptions& o) { return std::make_unique<VulkanEngine>(o); }
std::unique_ptr<ReferenceEngine> makeReferenceEngine(const EngineOptions& o) { return std::make_unique<EmbreeEngine>(o); }

std::optional<Engines> makeEngines(const EngineOptions& o) {
  try {
    return Engines{makeRendererEngine(o), makeReferenceEngine(o)};
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return std::nullopt;
  }
}

}  // namespace sb::cli
