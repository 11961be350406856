// flipErrorMap against NVIDIA FLIP 1.6's own float error maps (data/flip-golden/README.md says how
// they were made), every pixel bit for bit: the floating-point order of operations is the contract,
// so a faster FLIP (threads, reused planes, layout) must leave every bit where it was.
#include "shadowbench/harness/flip.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace sb {
namespace {

const std::filesystem::path kData = std::filesystem::path(HARNESS_TEST_DATA) / "flip-golden";

// As NVIDIA's tool reads an 8-bit PNG: each value divided by 255; grey in all three channels.
RgbImage readPng(const std::filesystem::path& file) {
  auto in = OIIO::ImageInput::open(file.string());
  if (!in) throw std::runtime_error("cannot open " + file.string() + ": " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  std::vector<uint8_t> bytes(static_cast<size_t>(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, bytes.data()))
    throw std::runtime_error("cannot read " + file.string() + ": " + in->geterror());
  RgbImage img{static_cast<uint32_t>(spec.width), static_cast<uint32_t>(spec.height), {}};
  img.rgb.resize(img.pixelCount() * 3);
  for (size_t p = 0; p < img.pixelCount(); ++p)
    for (int c = 0; c < 3; ++c)
      img.rgb[3 * p + c] = static_cast<float>(bytes[p * spec.nchannels + (spec.nchannels == 1 ? 0 : c)]) / 255.0f;
  return img;
}

std::vector<float> readMap(const std::filesystem::path& file, size_t count) {
  std::ifstream in(file, std::ios::binary);
  std::vector<float> map(count);
  in.read(reinterpret_cast<char*>(map.data()), static_cast<std::streamsize>(count * sizeof(float)));
  if (in.gcount() != static_cast<std::streamsize>(count * sizeof(float)) || in.peek() != EOF)
    throw std::runtime_error(file.string() + " does not hold exactly " + std::to_string(count) + " floats");
  return map;
}

bool sameBits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

class FlipGolden : public testing::TestWithParam<const char*> {};

TEST_P(FlipGolden, EveryPixelIsNvidiasBitForBit) {
  const std::string name = GetParam();
  const RgbImage reference = readPng(kData / (name + "-reference.png")), test = readPng(kData / (name + "-test.png"));
  const std::vector<float> expected = readMap(kData / (name + ".nvflip.f32"), reference.pixelCount());
  // Twice: the second call runs on the planes the first left behind. Then twice more against a
  // prepared reference (FlipReference), the harness's path for a still view's frames.
  const FlipReference prepared(reference);
  for (int call = 0; call < 4; ++call) {
    const std::vector<float> map = call < 2 ? flipErrorMap(reference, test) : flipErrorMap(prepared, test);
    ASSERT_EQ(map.size(), expected.size());
    size_t differing = 0, first = map.size();
    for (size_t i = 0; i < map.size(); ++i) {
      if (std::memcmp(&map[i], &expected[i], sizeof(float)) != 0) {
        if (differing++ == 0) first = i;
      }
    }
    EXPECT_EQ(differing, 0u) << name << ", call " << call << ": " << differing << " pixels differ; the first, pixel " << first
                             << " (x " << first % reference.width << ", y " << first / reference.width << "): "
                             << (first < map.size() ? map[first] : 0.0f) << " against NVIDIA's "
                             << (first < map.size() ? expected[first] : 0.0f);
  }
}

INSTANTIATE_TEST_SUITE_P(Pairs, FlipGolden,
                         testing::Values("colour-lion", "crop-16x9", "crop-5x3", "grey-jitter-flicker-reconstructed",
                                         "grey-lights-point", "grey-sponza-sun"),
                         [](const testing::TestParamInfo<const char*>& i) {
                           std::string s = i.param;
                           for (char& c : s)
                             if (c == '-') c = '_';
                           return s;
                         });

// The same pairs at other sizes than they were made at would be new golden data; what the planes'
// reuse must also survive is a call at another size between two of the same size.
TEST(FlipGoldenReuse, ASmallerCallBetweenTwoLargerOnesChangesNothing) {
  const RgbImage reference = readPng(kData / "colour-lion-reference.png"), test = readPng(kData / "colour-lion-test.png");
  const std::vector<float> expected = readMap(kData / "colour-lion.nvflip.f32", reference.pixelCount());
  const RgbImage smallRef = readPng(kData / "crop-5x3-reference.png"), smallTest = readPng(kData / "crop-5x3-test.png");
  (void)flipErrorMap(reference, test);
  EXPECT_TRUE(sameBits(flipErrorMap(smallRef, smallTest), readMap(kData / "crop-5x3.nvflip.f32", smallRef.pixelCount())));
  EXPECT_TRUE(sameBits(flipErrorMap(reference, test), expected));
}

}  // namespace
}  // namespace sb
