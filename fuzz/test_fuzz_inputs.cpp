// Every input a fuzzer found (tests/data/fuzz/<target>/), replayed through the function its target
// calls (inputs.h), in the normal build: each must end in a clean refusal that names the file and,
// where the file has fields, the field, or in the documented behaviour; never in a crash, another
// exception, or a result that breaks the round trip. kExpected holds the refusal each one gives.
#include "inputs.h"
#include "scratch_dir.h"

#include "shadowbench/vocabulary/diagnostics.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <vector>

namespace sb::fuzz {
namespace {

namespace fs = std::filesystem;

const fs::path kFound = FUZZ_FOUND;

const std::map<std::string, std::function<void(std::string_view)>> kTargets = {
    {"suite", fuzzSuite}, {"gltf", fuzzGltf}, {"exr", fuzzExr}, {"cache", fuzzCache}};

// target/file -> the start of one of the diagnostics it gives (the one the crash was in); "" where the
// input is accepted (or, for the cache, treated as a damaged entry, which is not an error).
const std::map<std::string, std::string> kExpected = {
    // A reference cache entry whose manifest is damaged is removed and rendered again, never an error.
    {"cache/frame_not_a_count.bin", ""},   // "frame": 1e20, cast to uint32_t (undefined behaviour)
    {"cache/size_not_a_count.bin", ""},    // "size": -1.5, cast to uintmax_t (undefined behaviour)
    {"cache/name_outside_entry.bin", ""},  // "../fuzz/frame_00000.exr": a file of another entry
    // Hangs: OpenEXR allocated (and zeroed) the 1.9 GB the attribute claims before finding the file short.
    {"exr/attribute_size_past_end_1.exr", "input.exr: header: attribute \"\\x01\\x01\" claims 1885692928 bytes, more than the 93 left"},
    {"exr/attribute_size_past_end_2.exr", "input.exr: header: attribute \"\\x01\\x01\" claims 1885692928 bytes, more than the 93 left"},
    {"exr/attribute_size_past_end_3.exr", "input.exr: header: attribute \"\\x01\\x01\" claims 1885692928 bytes, more than the 149 left"},
    // Errors about a key the file does not hold read the path of a node with no layers (undefined).
    {"suite/path_key_without_t.json", "input.json: scenarios[0].camera.path[1].t: path times must increase"},
    {"suite/rigid_key_without_t.json", "input.json: scenarios[0].geometry[2].animation.rigid[1].t: keyframe times must increase"},
    {"suite/clip_name_missing.json", "input.json: scenarios[4].geometry[0].animation.clip.name: \"assets/Fox/glTF/Fox.gltf\" has no animation \"\""},
    // std::stoul threw std::out_of_range out of the parser.
    {"suite/clip_index_too_long.json", "input.json: scenarios[0].geometry[0].animation.clip.name: \"assets/Fox/glTF/Fox.gltf\" has no animation \"99999999999999999999999\""},
    {"gltf/accessor_count_wraps.gltf",  // count * components wrapped to 0, then written past the end
     "input.gltf: accessors[1].count: 4611686018427387904 elements, more than the 16777216 an accessor may have"},
    {"gltf/buffer_uri_too_long.gltf",  // std::filesystem threw ENAMETOOLONG through tinygltf
     "input.gltf: buffers[0].uri: a data: URI must be base64"},
    {"gltf/image_view_outside_buffer.glb",  // tinygltf passed bytes past its buffer's end (heap over-read)
     "input.glb: bufferViews[2]: lies outside its buffer"},
    {"gltf/truncated_embedded_png.glb",  // OpenImageIO leaked its error message
     "input.glb: images[0]: cannot decode the image: cannot read the image: the PNG is truncated"},
};

std::string bytesOf(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every diagnostic of the refusal, one a line; none when the input is accepted.
std::vector<std::string> outcome(const std::string& target, const fs::path& file) {
  std::vector<std::string> out;
  try {
    kTargets.at(target)(bytesOf(file));
  } catch (const InputError& e) {
    for (const Diagnostic& d : e.diagnostics().items()) {
      EXPECT_FALSE(d.file.empty()) << d.str();
      EXPECT_FALSE(d.message.empty()) << d.str();
      // Readers that take a path (OpenEXR's) name the scratch file: the folder is the process's own.
      std::string line = d.str();
      const std::string scratch = scratchDir().string() + "/";
      if (line.rfind(scratch, 0) == 0) line.erase(0, scratch.size());
      out.push_back(line);
    }
  }
  return out;
}

TEST(FuzzInputs, EveryFoundInputEndsInItsCleanRefusal) {
  size_t replayed = 0;
  for (const auto& [target, run] : kTargets) {
    if (!fs::is_directory(kFound / target)) continue;
    for (const fs::directory_entry& e : fs::directory_iterator(kFound / target)) {
      const std::string name = target + "/" + e.path().filename().string();
      SCOPED_TRACE(name);
      const std::vector<std::string> got = outcome(target, e.path());
      auto expected = kExpected.find(name);
      if (expected == kExpected.end()) {
        ADD_FAILURE() << "give " << name << " its expected refusal in kExpected; it gives\n"
                      << ::testing::PrintToString(got);
      } else if (expected->second.empty()) {
        EXPECT_THAT(got, ::testing::IsEmpty());
      } else {
        EXPECT_THAT(got, ::testing::Contains(::testing::StartsWith(expected->second)));
      }
      ++replayed;
    }
  }
  EXPECT_EQ(replayed, kExpected.size()) << "kExpected names an input that is not in tests/data/fuzz/";
}

}  // namespace
}  // namespace sb::fuzz
