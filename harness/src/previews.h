#pragma once
// The images a run writes beside its report for people (and report.html) to look at.
#include "shadowbench/harness/measure.h"
#include "shadowbench/harness/runner.h"
#include "shadowbench/harness/scenario_result.h"

namespace sb {

// The top of the temporal standard deviation heat map's scale. V lies in [0, 1], so its standard
// deviation over frames is at most 0.5 (half the frames 0, half 1): with 0.5 at the top nothing
// clips, and a colour means the same standard deviation in every scenario and every run.
inline constexpr float kTemporalStdScaleMax = 0.5f;
// The FLIP error is in [0, 1] by definition; its heat map spans exactly that.
inline constexpr float kFlipScaleMax = 1.0f;
// Frames of the strip, evenly spaced over the timed frames (fewer when there are fewer frames).
inline constexpr uint32_t kFrameStripLength = 4;

// Timed frame indices of the frame strip: `count` of them evenly spaced over [0, frames), first
// and last included, without repeats.
std::vector<uint32_t> frameStripIndices(uint32_t frames, uint32_t count = kFrameStripLength);

// Writes the scenario's previews under o.outDir/<suite>/<scenario>/ and records each in r.images
// (role -> path relative to the run folder), and the scale of each heat map in r.imageScales:
//   renderer, reference, difference  visibility of light 0 in the first referenced frame, and |difference|
//                                    (the renderer's denoised visibility where a gate reads `denoised`:
//                                    here and in the temporal map and the strip, what is judged is shown)
//   shadowmap, shadowmap_difference  the shadow maps' visibility of light 0 in that frame, and its |difference|
//                                    from the reference (where renderer.shadow_maps.enabled)
//   flip                             the LDR-FLIP error map of that frame in magma, [0, 1]
//   temporal_std                     per-pixel standard deviation of V over the timed frames in magma,
//                                    [0, kTemporalStdScaleMax] (with at least two timed frames)
//   frame_<k>                        the renderer's visibility in timed frame k (the frame strip)
// Does nothing without an output folder or a reference.
void writeImages(const RunOptions& o, const Suite& suite, const Scenario& s, const Measurements& m, ScenarioResult& r);

}  // namespace sb
