#include "inputs.h"

#include "scratch_dir.h"

#include "shadowbench/image/channel_image.h"

namespace sb::fuzz {

void fuzzExr(std::string_view bytes) { sb::readExr(writeScratchFile("input.exr", bytes)); }

}  // namespace sb::fuzz
