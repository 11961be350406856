#pragma once
// GPU timestamps around each pass: two queries per pass, read back after the frame's fence. Lavapipe
// has 64 valid bits and a period of 1 ns; the period is applied anyway.
#include "vk/device.h"

#include "shadowbench/vocabulary/names.h"

#include <map>
#include <string>
#include <vector>

namespace sb::vk {

class PassTimer {
 public:
  PassTimer(const Device& device, uint32_t maxPasses);
  ~PassTimer();
  PassTimer(const PassTimer&) = delete;
  PassTimer& operator=(const PassTimer&) = delete;

  void reset(VkCommandBuffer cmd);                       // start of the frame's command buffer
  void begin(VkCommandBuffer cmd, Pass pass);
  void end(VkCommandBuffer cmd, Pass pass);
  // After the frame's fence: milliseconds per pass, keyed by the pass's name (a pass timed twice adds up).
  std::map<std::string, double> read() const;

 private:
  const Device& mDevice;
  VkQueryPool mPool = VK_NULL_HANDLE;
  uint32_t mMax;
  std::vector<Pass> mPasses;  // pass of query pair i
};

}  // namespace sb::vk
