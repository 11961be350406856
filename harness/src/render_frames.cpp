#include "render_frames.h"

#include "shadowbench/harness/frame_loop.h"
#include <stdexcept>

namespace sb {

void Deadline::check(const std::string& what) const {
  if (secondsSince(start) > limitS) {
    throw std::runtime_error("time limit of " + std::to_string(static_cast<int>(limitS)) + " s exceeded during " + what);
  }
}

namespace {

std::vector<uint32_t> referenceFrames(const Scenario& s, uint32_t frames) {
  if (s.reference.frames.empty()) {
    std::vector<uint32_t> all(frames);
    for (uint32_t k = 0; k < frames; ++k) all[k] = k;
    return all;
  }
  std::vector<uint32_t> out;
  for (uint32_t k : s.reference.frames)
    if (k < frames) out.push_back(k);
  return out;
}

}  // namespace

uint32_t timingOnlyFrames(const Scenario& s, uint32_t frames) {
  if (s.timingFrames <= s.frames) return 0;
  return static_cast<uint32_t>(static_cast<uint64_t>(s.timingFrames - s.frames) * frames / s.frames);
}

Measurements renderScenario(const Scenario& s, const Scene& scene, RendererEngine& renderer, ReferenceEngine& reference,
                            const RenderRequest& request, const Deadline& deadline, std::map<std::string, double>& seconds) {
  Measurements m;
  auto t0 = Clock::now();
  FrameLoop loop(renderer, s, scene);
  loop.warmUp();
  deadline.check("warm-up frames");
  for (uint32_t k = 0; k < request.frames; ++k) {
    m.frames.push_back(loop.render(k % s.frames));
    deadline.check("frame " + std::to_string(k));
  }
  for (uint32_t k = 0; k < request.timingOnly; ++k) {
    m.timingOnlyPassMs.push_back(loop.renderForTiming((request.frames + k) % s.frames));
    deadline.check("timing frame " + std::to_string(request.frames + k));
  }
  // After the timed frames, not among them: state a renderer carries from frame to frame (history,
  // refitted structures, reused buffers) is what would make the second render of frame 0 differ.
  if (request.repeatFirst && request.frames > 0) {
    m.repeat = loop.render(0);
    deadline.check("the repeated frame 0");
  }
  seconds["render"] += secondsSince(t0);
  auto t1 = Clock::now();
  for (uint32_t k : referenceFrames(s, std::min(request.frames, s.frames))) {
    // Timed frame k is scenario frame k here (k < s.frames): matched mode takes its shaded points.
    m.references[k] = s.reference.mode == ReferenceMode::Matched
                          ? reference.matchedReference(s, scene, k, m.frames[k].buffers)
                          : reference.reference(s, scene, k);
    deadline.check("the reference of frame " + std::to_string(k));
  }
  seconds["reference"] += secondsSince(t1);
  return m;
}

}  // namespace sb
