#include "shadowbench/image/channel_image.h"
#include "shadowbench/vocabulary/diagnostics.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <fstream>

namespace sb {
namespace {

namespace fs = std::filesystem;

fs::path tempDir() {
  fs::path d = fs::temp_directory_path() / ("sb-image-test-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

ChannelImage sample() {
  ChannelImage img(5, 3);
  std::vector<float>& v = img.add("V.0");
  for (size_t i = 0; i < v.size(); ++i) v[i] = static_cast<float>(i) / 14.0f;
  img.add("N.X", -1.0f);
  img.add("depth", 1e30f);
  return img;
}

TEST(ChannelImage, AddFindAndReplace) {
  ChannelImage img = sample();
  EXPECT_EQ(img.names.size(), 3u);
  EXPECT_EQ(img.at("N.X")[4], -1.0f);
  img.add("N.X", 2.0f);
  EXPECT_EQ(img.names.size(), 3u);
  EXPECT_EQ(img.at("N.X")[0], 2.0f);
  EXPECT_EQ(img.find("missing"), nullptr);
  EXPECT_THROW(img.at("missing"), std::out_of_range);
}

TEST(ChannelImage, ExrRoundTripKeepsNamesAndBits) {
  fs::path f = tempDir() / "round.exr";
  ChannelImage img = sample();
  writeExr(f, img);
  ChannelImage back = readExr(f);
  EXPECT_EQ(back.width, 5u);
  EXPECT_EQ(back.height, 3u);
  for (size_t c = 0; c < img.names.size(); ++c) {
    ASSERT_NE(back.find(img.names[c]), nullptr) << img.names[c];
    EXPECT_EQ(back.at(img.names[c]), img.channels[c]) << img.names[c];
  }
  EXPECT_FALSE(fs::exists(f.string() + ".tmp." + std::to_string(::getpid())));
}

TEST(ChannelImage, TruncatedOrMissingExrIsAnInputErrorNamingTheFile) {
  fs::path f = tempDir() / "cut.exr";
  writeExr(f, sample());
  fs::resize_file(f, fs::file_size(f) / 2);
  try {
    readExr(f);
    FAIL() << "read a truncated file";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cut.exr"), std::string::npos) << e.what();
  }
  EXPECT_THROW(readExr(tempDir() / "none.exr"), InputError);
}

TEST(ChannelImage, PngGreyIsSrgbEncoded) {
  fs::path f = tempDir() / "grey.png";
  writePngGrey(f, 3, 1, {0.0f, 0.5f, 1.0f});
  auto in = OIIO::ImageInput::open(f.string());
  ASSERT_TRUE(in);
  std::vector<uint8_t> px(3);
  ASSERT_TRUE(in->read_image(0, 0, 0, 1, OIIO::TypeDesc::UINT8, px.data()));
  EXPECT_EQ(px[0], 0);
  EXPECT_EQ(px[1], 188);  // sRGB(0.5) = 0.7354
  EXPECT_EQ(px[2], 255);
  EXPECT_NEAR(linearToSrgb(0.5f), 0.7354f, 1e-4f);
}

}  // namespace
}  // namespace sb
