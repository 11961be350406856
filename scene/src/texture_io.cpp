#include "shadowbench/scene/texture_io.h"

#include "shadowbench/vocabulary/diagnostics.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

namespace sb {

namespace {

OIIO::ImageSpec readConfig() {
  OIIO::ImageSpec config;
  // Keep colour as authored: OpenImageIO otherwise premultiplies PNG colour by alpha.
  config.attribute("oiio:UnassociatedAlpha", 1);
  return config;
}

Texture readAll(OIIO::ImageInput* in, const std::string& name) {
  if (!in) throw InputError(name, "", "cannot read the image: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  int channels = std::min(spec.nchannels, 4);
  if (spec.width <= 0 || spec.height <= 0 || channels < 1) throw InputError(name, "", "the image has no pixels");
  std::vector<uint8_t> src(static_cast<size_t>(spec.width) * spec.height * channels);
  if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, src.data())) {
    throw InputError(name, "", "cannot decode the image: " + in->geterror());
  }
  Texture t;
  t.name = name;
  t.width = spec.width;
  t.height = spec.height;
  t.rgba.resize(static_cast<size_t>(t.width) * t.height * 4);
  for (size_t p = 0, n = static_cast<size_t>(t.width) * t.height; p < n; ++p) {
    const uint8_t* s = &src[p * channels];
    uint8_t* d = &t.rgba[p * 4];
    // Grey (1 channel), grey + alpha (2), RGB (3) or RGBA (4); missing alpha is opaque.
    d[0] = s[0];
    d[1] = channels >= 3 ? s[1] : s[0];
    d[2] = channels >= 3 ? s[2] : s[0];
    d[3] = channels == 2 ? s[1] : channels == 4 ? s[3] : 255;
  }
  return t;
}

}  // namespace

Texture loadTexture(const std::filesystem::path& file, const std::string& name) {
  OIIO::ImageSpec config = readConfig();
  auto in = OIIO::ImageInput::open(file.string(), &config);
  return readAll(in.get(), name);
}

Texture decodeTexture(const std::vector<uint8_t>& bytes, const std::string& extension, const std::string& name) {
  OIIO::ImageSpec config = readConfig();
  OIIO::Filesystem::IOMemReader memory(const_cast<uint8_t*>(bytes.data()), bytes.size());
  // OpenImageIO 2.4's open() takes the proxy from the config once a config is given.
  OIIO::Filesystem::IOProxy* proxy = &memory;
  config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
  auto in = OIIO::ImageInput::open("embedded" + extension, &config, &memory);
  return readAll(in.get(), name);
}

}  // namespace sb
