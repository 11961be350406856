// Multi-channel OpenEXR through the OpenEXR library itself (OpenImageIO would do, but this keeps the
// channel names exactly as given).
#include "shadowbench/image/channel_image.h"

#include "exr_header_check.h"
#include "shadowbench/vocabulary/diagnostics.h"
#include "shadowbench/vocabulary/files.h"
#include "shadowbench/vocabulary/limits.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfThreading.h>

#include <algorithm>
#include <thread>


namespace sb {

namespace fs = std::filesystem;

void writeExr(const fs::path& file, const ChannelImage& image) {
  if (image.width == 0 || image.height == 0) throw std::runtime_error(file.string() + ": cannot write an empty image");
  try {
    writeFileAtomically(file, [&](const fs::path& tmp) {
      Imf::Header header(static_cast<int>(image.width), static_cast<int>(image.height));
      header.compression() = Imf::ZIP_COMPRESSION;
      Imf::FrameBuffer fb;
      const size_t stride = sizeof(float) * image.width;
      for (size_t c = 0; c < image.names.size(); ++c) {
        if (image.channels[c].size() != image.pixelCount()) {
          throw std::runtime_error("channel \"" + image.names[c] + "\" has the wrong number of pixels");
        }
        header.channels().insert(image.names[c], Imf::Channel(Imf::FLOAT));
        fb.insert(image.names[c], Imf::Slice(Imf::FLOAT, const_cast<char*>(reinterpret_cast<const char*>(image.channels[c].data())),
                                             sizeof(float), stride));
      }
      Imf::OutputFile out(tmp.c_str(), header);
      out.setFrameBuffer(fb);
      out.writePixels(static_cast<int>(image.height));
    });
  } catch (const std::exception& e) {
    throw std::runtime_error(file.string() + ": cannot write OpenEXR: " + e.what());
  }
}

namespace {

// A frame no larger than the suite format allows (vocabulary/limits.h), refused by its header's
// fields before the pixels are allocated.
void checkSize(const fs::path& file, const Imath::Box2i& dw, const Imf::ChannelList& channels) {
  const int64_t width = int64_t(dw.max.x) - dw.min.x + 1, height = int64_t(dw.max.y) - dw.min.y + 1;
  if (width < 1 || height < 1 || width > kMaxFrameSide || height > kMaxFrameSide ||
      uint64_t(width) * uint64_t(height) > kMaxFramePixels) {
    throw InputError(file.string(), "dataWindow",
                     std::to_string(width) + "x" + std::to_string(height) + " is not a frame shadowbench reads (at most " +
                         std::to_string(kMaxFrameSide) + " per side and " + std::to_string(kMaxFramePixels) + " pixels)");
  }
  size_t count = 0;
  for (auto it = channels.begin(); it != channels.end(); ++it) ++count;
  if (count > kMaxFrameChannels) {
    throw InputError(file.string(), "channels",
                     std::to_string(count) + " channels, more than the " + std::to_string(kMaxFrameChannels) + " a frame may have");
  }
}

}  // namespace

ChannelImage readExr(const fs::path& file) {
  std::error_code ec;  // a name too long for the file system is no such file too, not an exception
  if (!fs::is_regular_file(file, ec)) throw InputError(file.string(), "", "no such file");
  checkExrHeader(file);
  // OpenEXR's process-wide settings, once. Its own limit on a side, checked as it reads the header,
  // before it sizes its offset tables by the data window (checkSize below adds the limits on pixels
  // and channels). And its thread pool, idle otherwise, which decodes a file's ZIP blocks: a cached
  // nightly reads 224 reference frames, and their decoding was most of its cached references' time.
  static const int threads = [] {
    Imf::Header::setMaxImageSize(static_cast<int>(kMaxFrameSide), static_cast<int>(kMaxFrameSide));
    const int n = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    Imf::setGlobalThreadCount(n);
    return n;
  }();
  try {
    Imf::InputFile in(file.c_str(), threads);
    const Imath::Box2i dw = in.header().dataWindow();
    checkSize(file, dw, in.header().channels());
    // Before anything is allocated: a header may claim far more pixels than the file holds.
    if (!in.isComplete()) throw InputError(file.string(), "", "the OpenEXR file is incomplete (truncated?)");
    ChannelImage image(static_cast<uint32_t>(dw.max.x - dw.min.x + 1), static_cast<uint32_t>(dw.max.y - dw.min.y + 1));
    Imf::FrameBuffer fb;
    const size_t stride = sizeof(float) * image.width;
    for (auto it = in.header().channels().begin(); it != in.header().channels().end(); ++it) {
      std::vector<float>& c = image.add(it.name());
      // The slice base is offset so that the data window's corner lands on element 0.
      char* base = reinterpret_cast<char*>(c.data()) - dw.min.x * static_cast<ptrdiff_t>(sizeof(float)) -
                   dw.min.y * static_cast<ptrdiff_t>(stride);
      fb.insert(it.name(), Imf::Slice(Imf::FLOAT, base, sizeof(float), stride));
    }
    in.setFrameBuffer(fb);
    in.readPixels(dw.min.y, dw.max.y);
    return image;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(file.string(), "", std::string("cannot read OpenEXR: ") + e.what());
  }
}

}  // namespace sb
