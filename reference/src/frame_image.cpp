#include "shadowbench/reference/frame_image.h"

namespace sb::reference {

ChannelImage toChannelImage(const ReferenceFrame& frame) {
  ChannelImage image(frame.width, frame.height);
  for (size_t l = 0; l < frame.lights.size(); ++l) {
    image.add(channelName(LightChannel::Visibility, l)) = frame.lights[l].visibility;
    image.add(channelName(LightChannel::StdError, l)) = frame.lights[l].stdError;
    image.add(channelName(LightChannel::HitT, l)) = frame.lights[l].hitT;
    if (!frame.lights[l].culled.empty()) image.add(channelName(LightChannel::Culled, l)) = frame.lights[l].culled;
  }
  image.add(std::string(kCoverageChannel)) = frame.coverage;
  image.add(std::string(kDepthChannel)) = frame.depth;
  addVectorChannels(image, VectorChannel::Normal, frame.normal);
  addVectorChannels(image, VectorChannel::Position, frame.position);
  return image;
}

void writeFrameFiles(const ReferenceFrame& frame, const std::filesystem::path& exr, const std::filesystem::path& png) {
  writeExr(exr, toChannelImage(frame));
  if (!frame.lights.empty()) writePngGrey(png, frame.width, frame.height, frame.lights[0].visibility);
}

}  // namespace sb::reference
