#pragma once
// One fuzz input through what shadowbench does with such a file. The libFuzzer targets
// (fuzz_target.cpp) and the regression test of every input a fuzzer found (test_fuzz_inputs.cpp)
// call the same functions, so a saved input replays exactly what crashed.
//
// Each returns normally or throws InputError naming the file and field: the clean refusal. Any other
// exception, a crash or a sanitizer report is a bug.
#include <string_view>

namespace sb::fuzz {

// A suite file (suites/*.json), read as if it were in the repository's suites/ folder, so asset paths
// such as "assets/Fox/glTF/Fox.gltf" resolve. A suite that parses must come back the same from its
// resolved JSON (toJson), and the scene of each scenario and control is built, glTF items left out:
// loading glTF is the gltf target's, and Sponza's textures would take most of every run.
void fuzzSuite(std::string_view bytes);

// A glTF file, .gltf or .glb (told apart by the GLB magic, as the loader does), loaded with every
// base colour texture, then again with its first clip when it has one, and evaluated at a few times.
// External files it names are looked for beside it, in an empty scratch folder.
void fuzzGltf(std::string_view bytes);

// An OpenEXR file through the reader the harness uses for every frame (readExr).
void fuzzExr(std::string_view bytes);

// A reference cache entry: the manifest's text, a NUL byte, then the bytes of frame_00000.exr. In the
// manifest, @SIZE@ and @HASH@ are replaced by that file's size and content hash before it is written,
// so a mutated image still passes the manifest's check and reaches the EXR reader (a fuzzer would
// never guess a 128-bit hash). The entry is asked for with key "fuzz" and frame 0, as the harness
// asks for one, and each frame's EXR it hands out is read.
void fuzzCache(std::string_view bytes);

}  // namespace sb::fuzz
