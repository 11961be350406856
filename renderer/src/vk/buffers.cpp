#include "vk/buffers.h"

#include "vk/memory.h"

#include <algorithm>
#include <utility>

namespace sb::vk {

Buffer::Buffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage, Memory memory)
    : mDevice(device.handle()), mSize(size) {
  VkBufferCreateInfo ci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  ci.size = size;
  // Any device-local buffer may be a staging copy's source or destination.
  ci.usage = usage | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT;
  if (memory == Memory::Device) ci.usage |= VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  ci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  check(vkCreateBuffer(mDevice, &ci, nullptr, &mBuffer), "vkCreateBuffer");
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(mDevice, mBuffer, &req);
  VkMemoryAllocateFlagsInfo flags{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_FLAGS_INFO};
  flags.flags = VK_MEMORY_ALLOCATE_DEVICE_ADDRESS_BIT;
  VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  ai.pNext = &flags;
  ai.allocationSize = req.size;
  const MemoryType type = findMemoryType(device.physical(), req.memoryTypeBits,
                                         memory == Memory::Device ? VkMemoryPropertyFlags{VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT} : kHostFlags);
  ai.memoryTypeIndex = type.index;
  check(vkAllocateMemory(mDevice, &ai, nullptr, &mMemory), "vkAllocateMemory (buffer)");
  check(vkBindBufferMemory(mDevice, mBuffer, mMemory, 0), "vkBindBufferMemory");
  const bool host = (type.flags & kHostFlags) == kHostFlags;
  if (memory == Memory::Upload || (host && !device.forceStaging())) {
    check(vkMapMemory(mDevice, mMemory, 0, VK_WHOLE_SIZE, 0, &mMapped), "vkMapMemory");
  }
  VkBufferDeviceAddressInfo bi{VK_STRUCTURE_TYPE_BUFFER_DEVICE_ADDRESS_INFO};
  bi.buffer = mBuffer;
  mAddress = vkGetBufferDeviceAddress(mDevice, &bi);
}

Buffer& Buffer::operator=(Buffer&& o) noexcept {
  if (this != &o) {
    release();
    mDevice = std::exchange(o.mDevice, VK_NULL_HANDLE);
    mBuffer = std::exchange(o.mBuffer, VK_NULL_HANDLE);
    mMemory = std::exchange(o.mMemory, VK_NULL_HANDLE);
    mSize = std::exchange(o.mSize, 0);
    mAddress = std::exchange(o.mAddress, 0);
    mMapped = std::exchange(o.mMapped, nullptr);
  }
  return *this;
}

Buffer::~Buffer() { release(); }

void Buffer::release() {
  if (mBuffer) vkDestroyBuffer(mDevice, mBuffer, nullptr);
  if (mMemory) vkFreeMemory(mDevice, mMemory, nullptr);  // unmaps implicitly
  mBuffer = VK_NULL_HANDLE;
  mMemory = VK_NULL_HANDLE;
  mMapped = nullptr;
}

void Buffer::write(const void* src, size_t bytes, size_t offset) {
  if (offset + bytes > mSize) throw RenderError("internal: buffer write past its end");
  if (!mMapped) throw RenderError("internal: writing a buffer the CPU cannot see (use upload)");
  if (bytes) std::memcpy(static_cast<char*>(mMapped) + offset, src, bytes);
}

void ensureSize(Buffer& buffer, const Device& device, VkDeviceSize size, VkBufferUsageFlags usage, Memory memory) {
  // Vulkan forbids zero-sized buffers; a scene without textures still binds a 16-byte one.
  size = std::max<VkDeviceSize>(size, 16);
  if (!buffer.valid() || buffer.size() < size) buffer = Buffer(device, size, usage, memory);
}

void upload(const Device& device, Buffer& dst, const void* src, size_t bytes, size_t offset) {
  if (bytes == 0) return;
  if (dst.mapped()) {
    dst.write(src, bytes, offset);
    return;
  }
  if (offset + bytes > dst.size()) throw RenderError("internal: buffer upload past its end");
  Buffer staging(device, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, Memory::Upload);
  staging.write(src, bytes);
  VkCommandBuffer cmd = device.beginCommands();
  const VkBufferCopy region{0, offset, bytes};
  vkCmdCopyBuffer(cmd, staging.handle(), dst.handle(), 1, &region);
  device.submitAndWait(cmd);  // waits, so the staging buffer may go
}

void Readback::fetch(const Device& device, std::span<const Buffer* const> buffers) {
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  for (const Buffer* b : buffers) {
    if (b->mapped()) continue;
    auto it = std::find_if(mStaged.begin(), mStaged.end(), [&](const Staged& s) { return s.source == b->handle(); });
    if (it == mStaged.end()) it = mStaged.insert(mStaged.end(), Staged{b->handle(), Buffer()});
    ensureSize(it->copy, device, b->size(), VK_BUFFER_USAGE_TRANSFER_DST_BIT, Memory::Upload);
    if (!cmd) {
      cmd = device.beginCommands();
      // The frame's writes (it was waited for) made visible to the copies.
      memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                    VK_ACCESS_2_TRANSFER_READ_BIT);
    }
    const VkBufferCopy region{0, 0, b->size()};
    vkCmdCopyBuffer(cmd, b->handle(), it->copy.handle(), 1, &region);
  }
  // Staging buffers of outputs that are gone (resized, or another pass's) are let go.
  std::erase_if(mStaged, [&](const Staged& s) {
    return std::none_of(buffers.begin(), buffers.end(), [&](const Buffer* b) { return b->handle() == s.source && !b->mapped(); });
  });
  if (!cmd) return;
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                VK_ACCESS_2_HOST_READ_BIT);
  device.submitAndWait(cmd);
}

const void* Readback::bytes(const Buffer& buffer) const {
  if (buffer.mapped()) return buffer.as<void>();
  for (const Staged& s : mStaged) {
    if (s.source == buffer.handle()) return s.copy.as<void>();
  }
  throw RenderError("internal: an output read back before Readback::fetch");
}

Image::Image(const Device& device, uint32_t width, uint32_t height, VkFormat format, VkImageUsageFlags usage,
             VkImageAspectFlags aspect)
    : mDevice(device.handle()), mFormat(format), mAspect(aspect) {
  VkImageCreateInfo ci{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  ci.imageType = VK_IMAGE_TYPE_2D;
  ci.format = format;
  ci.extent = {width, height, 1};
  ci.mipLevels = 1;
  ci.arrayLayers = 1;
  ci.samples = VK_SAMPLE_COUNT_1_BIT;
  ci.tiling = VK_IMAGE_TILING_OPTIMAL;
  ci.usage = usage;
  ci.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  check(vkCreateImage(mDevice, &ci, nullptr, &mImage), "vkCreateImage");
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(mDevice, mImage, &req);
  VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  ai.allocationSize = req.size;
  ai.memoryTypeIndex = findMemoryType(device.physical(), req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT).index;
  check(vkAllocateMemory(mDevice, &ai, nullptr, &mMemory), "vkAllocateMemory (image)");
  check(vkBindImageMemory(mDevice, mImage, mMemory, 0), "vkBindImageMemory");
  VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  vi.image = mImage;
  vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
  vi.format = format;
  vi.subresourceRange = {aspect, 0, 1, 0, 1};
  check(vkCreateImageView(mDevice, &vi, nullptr, &mView), "vkCreateImageView");
}

Image& Image::operator=(Image&& o) noexcept {
  if (this != &o) {
    release();
    mDevice = std::exchange(o.mDevice, VK_NULL_HANDLE);
    mImage = std::exchange(o.mImage, VK_NULL_HANDLE);
    mView = std::exchange(o.mView, VK_NULL_HANDLE);
    mMemory = std::exchange(o.mMemory, VK_NULL_HANDLE);
    mFormat = o.mFormat;
    mAspect = o.mAspect;
  }
  return *this;
}

Image::~Image() { release(); }

void Image::release() {
  if (mView) vkDestroyImageView(mDevice, mView, nullptr);
  if (mImage) vkDestroyImage(mDevice, mImage, nullptr);
  if (mMemory) vkFreeMemory(mDevice, mMemory, nullptr);
  mView = VK_NULL_HANDLE;
  mImage = VK_NULL_HANDLE;
  mMemory = VK_NULL_HANDLE;
}

void transition(VkCommandBuffer cmd, const Image& image, VkImageLayout from, VkImageLayout to) {
  VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
  b.srcStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  b.srcAccessMask = VK_ACCESS_2_MEMORY_WRITE_BIT;
  b.dstStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  b.dstAccessMask = VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;
  b.oldLayout = from;
  b.newLayout = to;
  b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image.handle();
  b.subresourceRange = {image.aspect(), 0, 1, 0, 1};
  VkDependencyInfo d{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  d.imageMemoryBarrierCount = 1;
  d.pImageMemoryBarriers = &b;
  vkCmdPipelineBarrier2(cmd, &d);
}

void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
  VkMemoryBarrier2 b{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
  b.srcStageMask = srcStage;
  b.srcAccessMask = srcAccess;
  b.dstStageMask = dstStage;
  b.dstAccessMask = dstAccess;
  VkDependencyInfo d{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  d.memoryBarrierCount = 1;
  d.pMemoryBarriers = &b;
  vkCmdPipelineBarrier2(cmd, &d);
}

}  // namespace sb::vk
