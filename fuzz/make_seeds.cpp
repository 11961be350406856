// Seeds for the exr and cache fuzz targets, which the repository has no files for: small images in
// the layout the reference writes (writeExr: float channels, ZIP), the same pixels in every other
// compression, half and uint channels, tiled, and with a data window away from the origin; and cache
// entries in the cache target's format (inputs.h: manifest, NUL, EXR).
//
// usage: fuzz_make_seeds OUT   (writes OUT/exr and OUT/cache)
#include "shadowbench/image/channel_image.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <ImfTiledOutputFile.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

constexpr int kWidth = 8, kHeight = 4;

// What a reference frame of one light holds (frame_image.h), with values that vary per pixel.
sb::ChannelImage referenceLike() {
  sb::ChannelImage image(kWidth, kHeight);
  const char* names[] = {"V.0", "V_stderr.0", "hitT.0", "coverage", "depth", "N.X", "N.Y", "N.Z", "P.X", "P.Y", "P.Z"};
  for (size_t c = 0; c < std::size(names); ++c) {
    std::vector<float>& v = image.add(names[c]);
    for (size_t p = 0; p < v.size(); ++p) v[p] = static_cast<float>((p * 7 + c * 3) % 11) / 10.0f;
  }
  return image;
}

std::string bytesOf(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The same pixels through OpenEXR directly, in a layout or compression writeExr never makes.
void writeVariant(const fs::path& file, Imf::Compression compression, Imf::PixelType type, bool tiled, int originX) {
  Imath::Box2i window({originX, -1}, {originX + kWidth - 1, kHeight - 2});
  Imf::Header header(window, window);
  header.compression() = compression;
  std::vector<float> f(kWidth * kHeight);
  std::vector<uint32_t> u(kWidth * kHeight);
  std::vector<half> h(kWidth * kHeight);
  for (int p = 0; p < kWidth * kHeight; ++p) f[p] = static_cast<float>(p) / 7.0f, u[p] = p, h[p] = f[p];
  char* base = type == Imf::FLOAT ? reinterpret_cast<char*>(f.data())
               : type == Imf::UINT ? reinterpret_cast<char*>(u.data())
                                   : reinterpret_cast<char*>(h.data());
  const size_t size = type == Imf::HALF ? sizeof(half) : sizeof(float);
  base -= (window.min.x + window.min.y * static_cast<ptrdiff_t>(kWidth)) * static_cast<ptrdiff_t>(size);
  Imf::FrameBuffer fb;
  for (const char* name : {"V.0", "depth"}) {
    header.channels().insert(name, Imf::Channel(type));
    fb.insert(name, Imf::Slice(type, base, size, size * kWidth));
  }
  if (tiled) {
    header.setTileDescription(Imf::TileDescription(4, 2, Imf::ONE_LEVEL));
    Imf::TiledOutputFile out(file.c_str(), header);
    out.setFrameBuffer(fb);
    out.writeTiles(0, out.numXTiles() - 1, 0, out.numYTiles() - 1);
  } else {
    Imf::OutputFile out(file.c_str(), header);
    out.setFrameBuffer(fb);
    out.writePixels(kHeight);
  }
}

void writeCacheSeed(const fs::path& file, const std::string& manifest, const std::string& exr) {
  std::ofstream(file, std::ios::binary) << manifest << '\0' << exr;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fuzz_make_seeds OUT\n";
    return 2;
  }
  const fs::path out = argv[1];
  for (const char* target : {"exr", "cache"}) {
    fs::remove_all(out / target);
    fs::create_directories(out / target);
  }
  sb::writeExr(out / "exr" / "reference_frame.exr", referenceLike());
  struct Variant {
    const char* name;
    Imf::Compression compression;
    Imf::PixelType type;
    bool tiled;
  };
  const Variant variants[] = {
      {"none", Imf::NO_COMPRESSION, Imf::FLOAT, false}, {"rle", Imf::RLE_COMPRESSION, Imf::FLOAT, false},
      {"zips", Imf::ZIPS_COMPRESSION, Imf::FLOAT, false}, {"piz", Imf::PIZ_COMPRESSION, Imf::HALF, false},
      {"pxr24", Imf::PXR24_COMPRESSION, Imf::FLOAT, false}, {"b44", Imf::B44_COMPRESSION, Imf::HALF, false},
      {"b44a", Imf::B44A_COMPRESSION, Imf::HALF, false}, {"dwaa", Imf::DWAA_COMPRESSION, Imf::HALF, false},
      {"dwab", Imf::DWAB_COMPRESSION, Imf::FLOAT, false}, {"uint", Imf::ZIP_COMPRESSION, Imf::UINT, false},
      {"tiled", Imf::ZIP_COMPRESSION, Imf::FLOAT, true}, {"tiled_half_rle", Imf::RLE_COMPRESSION, Imf::HALF, true},
  };
  for (const Variant& v : variants) writeVariant(out / "exr" / (std::string(v.name) + ".exr"), v.compression, v.type, v.tiled, 3);

  const std::string frame = bytesOf(out / "exr" / "reference_frame.exr");
  const std::string record = R"({"name": "frame_00000.exr", "size": @SIZE@, "hash": "@HASH@"})";
  auto manifest = [&](const std::string& key, const std::string& frames) {
    return R"({"key": ")" + key + R"(", "scenario": "fuzz", "reference_code": "0", "frames": [)" + frames + "]}";
  };
  auto frameRecord = [&](int index, bool png) {
    return R"({"frame": )" + std::to_string(index) + R"(, "time": 0.0, "exr": )" + record +
           (png ? R"(, "png": )" + record : std::string()) + R"(, "mean_std_error": [0.01], "max_std_error": [0.1]})";
  };
  writeCacheSeed(out / "cache" / "entry.bin", manifest("fuzz", frameRecord(0, true)), frame);
  writeCacheSeed(out / "cache" / "entry_without_png.bin", manifest("fuzz", frameRecord(0, false)), frame);
  writeCacheSeed(out / "cache" / "entry_half_piz.bin", manifest("fuzz", frameRecord(0, true)), bytesOf(out / "exr" / "piz.exr"));
  writeCacheSeed(out / "cache" / "entry_tiled.bin", manifest("fuzz", frameRecord(0, false)), bytesOf(out / "exr" / "tiled.exr"));
  writeCacheSeed(out / "cache" / "two_frames.bin", manifest("fuzz", frameRecord(0, true) + ", " + frameRecord(1, false)), frame);
  writeCacheSeed(out / "cache" / "other_key.bin", manifest("0123456789abcdef0123456789abcdef", frameRecord(0, true)), frame);
  std::cout << "exr: " << std::size(variants) + 1 << " seeds\ncache: 6 seeds\n";
  return 0;
}
