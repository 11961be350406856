#include "shadowbench/image/channel_image.h"
#include "shadowbench/vocabulary/diagnostics.h"

#include "file_size_limit.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <fstream>
#include <random>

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

// The files of a folder, temporaries included.
std::vector<std::string> filesIn(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

// Noise does not compress: its PNG and EXR are larger than the cap the tests below set.
std::vector<float> noise(size_t n) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<float> v(n);
  for (float& x : v) x = u(rng);
  return v;
}

// A full disk while a PNG is written: an error that names the file and says why, the PNG written
// before still whole, no temporary left. OpenImageIO 2.4's PNG writer reports success on a short
// write, so without a check of our own the run kept a truncated preview as if it were whole.
TEST(ChannelImage, APngWriteThatRunsOutOfSpaceFailsAndKeepsTheOldFile) {
  const fs::path dir = tempDir() / "full-png";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path f = dir / "preview.png";
  writePngGrey(f, 3, 1, {0.0f, 0.5f, 1.0f});
  const auto before = fs::file_size(f);
  try {
    const test::FileSizeLimit full(4096);
    writePngGrey(f, 128, 128, noise(128 * 128));
    FAIL() << "a PNG larger than the file size limit was written";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(f.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("File too large"), std::string::npos) << e.what();
  }
  EXPECT_EQ(filesIn(dir), std::vector<std::string>{"preview.png"});
  EXPECT_EQ(fs::file_size(f), before);
  auto in = OIIO::ImageInput::open(f.string());
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().width, 3);
  in.reset();
  fs::remove_all(dir);
}

TEST(ChannelImage, AnExrWriteThatRunsOutOfSpaceFailsAndKeepsTheOldFile) {
  const fs::path dir = tempDir() / "full-exr";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path f = dir / "frame.exr";
  writeExr(f, sample());
  ChannelImage big(128, 128);
  big.add("V.0") = noise(128 * 128);
  try {
    const test::FileSizeLimit full(4096);
    writeExr(f, big);
    FAIL() << "an EXR larger than the file size limit was written";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(f.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("File too large"), std::string::npos) << e.what();
  }
  EXPECT_EQ(filesIn(dir), std::vector<std::string>{"frame.exr"});
  EXPECT_EQ(readExr(f).width, 5u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sb
