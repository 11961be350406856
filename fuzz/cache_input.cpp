#include "inputs.h"

#include "scratch_dir.h"

#include "cache_entry.h"
#include "content_hash.h"

#include "shadowbench/image/channel_image.h"

#include <stdexcept>

namespace sb::fuzz {

namespace {

void replaceAll(std::string& text, std::string_view from, const std::string& to) {
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
}

}  // namespace

void fuzzCache(std::string_view bytes) {
  const size_t split = bytes.find('\0');
  std::string manifest(bytes.substr(0, split));
  const std::string_view exr = split == std::string_view::npos ? std::string_view{} : bytes.substr(split + 1);
  replaceAll(manifest, "@SIZE@", std::to_string(exr.size()));
  replaceAll(manifest, "@HASH@", reference::hashBytes(exr));
  const std::filesystem::path dir = scratchDir() / "cache" / "reference" / "fuzz";
  writeScratchFile("cache/reference/fuzz/frame_00000.exr", exr);
  writeScratchFile("cache/reference/fuzz/manifest.json", manifest);
  const std::optional<reference::CacheEntry> entry = reference::readCacheEntry(dir, "fuzz", {0});
  if (!entry) return;  // a damaged entry: never used, rendered again
  for (const reference::FrameFiles& f : entry->frames) {
    // An entry hands out its own files only.
    if (f.exr.parent_path() != dir || (!f.png.empty() && f.png.parent_path() != dir))
      throw std::logic_error("the entry names a file outside it: " + f.exr.string() + " " + f.png.string());
    sb::readExr(f.exr);
  }
}

}  // namespace sb::fuzz
