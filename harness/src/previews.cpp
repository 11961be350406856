#include "previews.h"

#include "shadowbench/harness/flip.h"
#include "shadowbench/harness/temporal_metrics.h"
#include "shadowbench/image/channel_image.h"
#include "shadowbench/image/magma.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

namespace sb {

namespace fs = std::filesystem;

std::vector<uint32_t> frameStripIndices(uint32_t frames, uint32_t count) {
  std::vector<uint32_t> out;
  if (frames == 0 || count == 0) return out;
  if (count == 1 || frames == 1) return {0};
  std::set<uint32_t> seen;
  for (uint32_t i = 0; i < count; ++i) {
    // Rounded, so the last index is exactly frames - 1.
    auto k = static_cast<uint32_t>(std::lround(static_cast<double>(i) * (frames - 1) / (count - 1)));
    if (seen.insert(k).second) out.push_back(k);
  }
  return out;
}

namespace {

// Per-pixel standard deviation over the frames (population, as temporal_metrics computes it for
// the temporal_std_* metrics, so the picture and the numbers agree).
std::vector<float> temporalStd(const std::vector<std::vector<float>>& frames, size_t pixels) {
  RegionMask all{std::vector<uint8_t>(pixels, 1), pixels};
  return temporalStats(frames, all).stdPerPixel;
}

// The channel the previews show: the denoiser's output where a gate of the scenario reads it and the
// renderer wrote it, so a person sees what is judged; else the raw visibility.
std::string previewChannel(const Scenario& s, const RenderedFrame& f) {
  const bool gatedOnDenoised =
      std::any_of(s.gates.begin(), s.gates.end(), [](const GateSpec& g) { return g.buffer == BufferName::Denoised; });
  const std::string denoised = channelName(LightChannel::Denoised, 0);
  return gatedOnDenoised && f.buffers.find(denoised) ? denoised : channelName(LightChannel::Visibility, 0);
}

}  // namespace

// Previews a person can look at. Paths are relative to the run folder. Only light 0 is shown: the
// report is for a person's first look, and the metrics cover every light.
void writeImages(const RunOptions& o, const Suite& suite, const Scenario& s, const Measurements& m, ScenarioResult& r) {
  // A rerun with more frames writes a different frame strip: drop what an earlier attempt recorded.
  r.images.clear();
  r.imageScales.clear();
  if (o.outDir.empty() || m.references.empty() || s.lights.empty()) return;
  const auto& [k, ref] = *m.references.begin();
  if (k >= m.frames.size()) return;
  const std::string channel = previewChannel(s, m.frames[k]);
  const std::vector<float>* test = m.frames[k].buffers.find(channel);
  const std::vector<float>* truth = ref.buffers.find(channelName(LightChannel::Visibility, 0));
  if (!test || !truth) return;
  fs::path rel = fs::path(suite.name) / s.name;
  fs::create_directories(o.outDir / rel);
  // An image is listed once it is whole on disk: a write that fails (a full disk) throws, and the
  // scenario's report must not point at a file that is not there.
  auto save = [&](const std::string& role, const std::function<void(const fs::path&)>& write) {
    const fs::path file = rel / (role + ".png");
    write(o.outDir / file);
    r.images[role] = file.generic_string();
  };

  auto fromTruth = [&](const std::vector<float>& v) {  // |v - reference| per pixel
    std::vector<float> d(v.size());
    for (size_t i = 0; i < d.size(); ++i) d[i] = std::abs(v[i] - (*truth)[i]);
    return d;
  };
  const std::vector<float> diff = fromTruth(*test);
  const std::pair<const char*, const std::vector<float>*> greys[] = {{"renderer", test}, {"reference", truth}, {"difference", &diff}};
  for (const auto& [role, values] : greys) save(role, [&](const fs::path& f) { writePngGrey(f, s.width, s.height, *values); });
  // The shadow maps' result beside the rays', on the same scale, where the scenario renders both.
  if (const std::vector<float>* sm = m.frames[k].buffers.find(channelName(LightChannel::Shadowmap, 0))) {
    const std::vector<float> smDiff = fromTruth(*sm);
    save("shadowmap", [&](const fs::path& f) { writePngGrey(f, s.width, s.height, *sm); });
    save("shadowmap_difference", [&](const fs::path& f) { writePngGrey(f, s.width, s.height, smDiff); });
  }

  // The same error map the flip_* metrics pool (flip.h), on its own absolute [0, 1] scale.
  std::vector<float> flip = flipErrorMap(greyFromLinear(*truth, s.width, s.height), greyFromLinear(*test, s.width, s.height), o.measure.flip);
  save("flip", [&](const fs::path& f) { writePngRgb8(f, s.width, s.height, magmaImage(flip, kFlipScaleMax)); });
  r.imageScales["flip"] = kFlipScaleMax;

  std::vector<std::vector<float>> timed;
  for (const RenderedFrame& f : m.frames)
    if (const std::vector<float>* v = f.buffers.find(channel)) timed.push_back(*v);
  // Every timed frame must have the channel, or index k would not be timed frame k.
  if (timed.size() != m.frames.size()) return;
  if (timed.size() >= 2) {
    save("temporal_std",
         [&](const fs::path& f) { writePngRgb8(f, s.width, s.height, magmaImage(temporalStd(timed, test->size()), kTemporalStdScaleMax)); });
    r.imageScales["temporal_std"] = kTemporalStdScaleMax;
  }
  for (uint32_t f : frameStripIndices(static_cast<uint32_t>(timed.size())))
    save("frame_" + std::to_string(f), [&](const fs::path& file) { writePngGrey(file, s.width, s.height, timed[f]); });
}

}  // namespace sb
