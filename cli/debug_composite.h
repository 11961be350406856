#pragma once
// `render`'s debug composite: grey, each light's shadow mask times N.L over a little ambient, from a
// frame's channels (V.<i>, coverage, N.*, P.*). A picture to look at, not a measure.
#include "shadowbench/image/channel_image.h"
#include "shadowbench/scene/light.h"

#include <vector>

namespace sb::cli {

std::vector<float> debugComposite(const ChannelImage& frame, const std::vector<Light>& lights);

}  // namespace sb::cli
