#pragma once
// Buffers and images. A buffer lives where its use says (Memory): what the GPU reads and writes each
// frame in device-local memory, what the CPU rewrites each frame in host-visible memory. A device-local
// buffer that is host-visible as well (lavapipe, integrated GPUs, resizable BAR) is mapped and written
// directly; elsewhere upload() and Readback copy through staging buffers. Every buffer has a device
// address. Images (raster attachments) live in device-local memory.
#include "vk/device.h"

#include <cstring>
#include <span>
#include <vector>

namespace sb::vk {

enum class Memory {
  Device,  // device-local: geometry, acceleration structures, the passes' outputs
  Upload,  // host-visible and coherent: inputs the CPU writes every frame (uniforms, instances)
};

class Buffer {
 public:
  Buffer() = default;
  Buffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage, Memory memory = Memory::Device);
  ~Buffer();
  Buffer(Buffer&& o) noexcept { *this = std::move(o); }
  Buffer& operator=(Buffer&& o) noexcept;
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;

  VkBuffer handle() const { return mBuffer; }
  VkDeviceSize size() const { return mSize; }
  VkDeviceAddress address() const { return mAddress; }
  bool valid() const { return mBuffer != VK_NULL_HANDLE; }
  // Whether the CPU can reach it directly: an Upload buffer always, a Device one where its memory is
  // host-visible too and the device does not force staging.
  bool mapped() const { return mMapped != nullptr; }

  // Only on a mapped buffer (an internal error elsewhere): upload() works on either.
  void write(const void* src, size_t bytes, size_t offset = 0);
  template <class T>
  const T* as() const {
    if (!mMapped) throw RenderError("internal: reading a buffer the CPU cannot see (use Readback)");
    return static_cast<const T*>(mMapped);
  }

 private:
  void release();
  VkDevice mDevice = VK_NULL_HANDLE;
  VkBuffer mBuffer = VK_NULL_HANDLE;
  VkDeviceMemory mMemory = VK_NULL_HANDLE;
  VkDeviceSize mSize = 0;
  VkDeviceAddress mAddress = 0;
  void* mMapped = nullptr;
};

// Grows (recreating) only when asked for more than it has: buffers are reused across frames.
void ensureSize(Buffer& buffer, const Device& device, VkDeviceSize size, VkBufferUsageFlags usage,
                Memory memory = Memory::Device);

// Writes bytes into dst at offset: directly where it is mapped, else through a staging buffer and a
// copy the device runs before this returns.
void upload(const Device& device, Buffer& dst, const void* src, size_t bytes, size_t offset = 0);

// The CPU's view of the passes' outputs after a frame: fetch() copies every buffer that is not mapped
// into a host-visible one of its own (one submission for all), and view() gives the bytes either way.
// Its staging buffers are kept, grown when an output grows.
class Readback {
 public:
  void fetch(const Device& device, std::span<const Buffer* const> buffers);
  template <class T>
  const T* view(const Buffer& buffer) const {
    return static_cast<const T*>(bytes(buffer));
  }

 private:
  const void* bytes(const Buffer& buffer) const;
  struct Staged {
    VkBuffer source;
    Buffer copy;
  };
  std::vector<Staged> mStaged;
};

class Image {
 public:
  Image() = default;
  Image(const Device& device, uint32_t width, uint32_t height, VkFormat format, VkImageUsageFlags usage,
        VkImageAspectFlags aspect);
  ~Image();
  Image(Image&& o) noexcept { *this = std::move(o); }
  Image& operator=(Image&& o) noexcept;
  Image(const Image&) = delete;
  Image& operator=(const Image&) = delete;

  VkImage handle() const { return mImage; }
  VkImageView view() const { return mView; }
  VkFormat format() const { return mFormat; }
  VkImageAspectFlags aspect() const { return mAspect; }

 private:
  void release();
  VkDevice mDevice = VK_NULL_HANDLE;
  VkImage mImage = VK_NULL_HANDLE;
  VkImageView mView = VK_NULL_HANDLE;
  VkDeviceMemory mMemory = VK_NULL_HANDLE;
  VkFormat mFormat = VK_FORMAT_UNDEFINED;
  VkImageAspectFlags mAspect = 0;
};

// One image layout transition as a full pipeline barrier (the frame is short and serial; precision over
// overlap).
void transition(VkCommandBuffer cmd, const Image& image, VkImageLayout from, VkImageLayout to);
// A global memory barrier between two stages.
void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);

}  // namespace sb::vk
