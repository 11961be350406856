#include "vk/timer.h"

#include <algorithm>

namespace sb::vk {

PassTimer::PassTimer(const Device& device, uint32_t maxPasses) : mDevice(device), mMax(maxPasses) {
  if (device.timestampValidBits() == 0) throw RenderError("the queue of '" + device.info().name + "' has no timestamps");
  VkQueryPoolCreateInfo ci{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  ci.queryType = VK_QUERY_TYPE_TIMESTAMP;
  ci.queryCount = 2 * maxPasses;
  check(vkCreateQueryPool(device.handle(), &ci, nullptr, &mPool), "vkCreateQueryPool");
}

PassTimer::~PassTimer() { vkDestroyQueryPool(mDevice.handle(), mPool, nullptr); }

void PassTimer::reset(VkCommandBuffer cmd) {
  vkCmdResetQueryPool(cmd, mPool, 0, 2 * mMax);
  mPasses.clear();
}

void PassTimer::begin(VkCommandBuffer cmd, Pass pass) {
  if (mPasses.size() >= mMax) throw RenderError("internal: more timed passes than the query pool holds");
  mPasses.push_back(pass);
  // ALL_COMMANDS: the timestamp waits for everything before it, so the pair brackets the pass alone.
  vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, mPool, static_cast<uint32_t>(2 * (mPasses.size() - 1)));
}

void PassTimer::end(VkCommandBuffer cmd, Pass pass) {
  if (mPasses.empty() || mPasses.back() != pass) throw RenderError("internal: timer end(" + std::string(toString(pass)) + ") without begin");
  vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, mPool, static_cast<uint32_t>(2 * (mPasses.size() - 1) + 1));
}

std::map<std::string, double> PassTimer::read() const {
  std::map<std::string, double> ms;
  if (mPasses.empty()) return ms;
  std::vector<uint64_t> t(2 * mPasses.size());
  check(vkGetQueryPoolResults(mDevice.handle(), mPool, 0, static_cast<uint32_t>(t.size()), t.size() * sizeof(uint64_t),
                              t.data(), sizeof(uint64_t), VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
        "vkGetQueryPoolResults");
  uint32_t bits = mDevice.timestampValidBits();
  uint64_t mask = bits >= 64 ? ~0ull : ((1ull << bits) - 1);
  for (size_t i = 0; i < mPasses.size(); ++i) {
    uint64_t d = (t[2 * i + 1] - t[2 * i]) & mask;  // wraps correctly within the valid bits
    ms[std::string(toString(mPasses[i]))] += static_cast<double>(d) * mDevice.timestampPeriodNs() * 1e-6;
  }
  return ms;
}

}  // namespace sb::vk
