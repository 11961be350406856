// libFuzzer's entry point for one target: SB_FUZZ_INPUT names its function in inputs.h (fuzz/CMakeLists.txt).
#include "inputs.h"

#include "shadowbench/vocabulary/diagnostics.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    sb::fuzz::SB_FUZZ_INPUT({reinterpret_cast<const char*>(data), size});
  } catch (const sb::InputError&) {
    // The clean refusal. Every other exception escapes, and libFuzzer reports the abort as a crash.
  }
  return 0;
}
