#pragma once
// The largest images shadowbench makes or reads. In one place because a frame the suite format allows
// must read back from the cache, and because a reader refuses a file that claims more before it
// allocates anything for it: a 300-byte OpenEXR or PNG header can claim gigabytes of pixels.
#include <cstddef>
#include <cstdint>

namespace sb {

// A scenario's resolution (suite format) and so every frame written or read back.
inline constexpr uint32_t kMaxFrameSide = 8192;
inline constexpr uint64_t kMaxFramePixels = 7680ull * 4320ull;  // 8K UHD; larger frames do not fit a nightly run

// A reference frame holds 4 channels per light (a scenario has at most 16) and 8 more; a file with far
// more is not one shadowbench wrote.
inline constexpr size_t kMaxFrameChannels = 256;

// Textures (glTF base colour, material overrides): 16384 is the largest 2D image Vulkan devices
// commonly take, and 8192 x 8192 RGBA8 is already 256 MiB before the renderer's copy; Sponza's largest
// is 2048 x 2048.
inline constexpr uint32_t kMaxTextureSide = 16384;
inline constexpr uint64_t kMaxTexturePixels = 8192ull * 8192ull;

}  // namespace sb
