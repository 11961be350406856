#pragma once
// The process's allocator policy, set once at start by the shadowbench binary and the benchmarks.

namespace sb {

// The harness allocates and frees large buffers for every frame and metric (FLIP's temporaries, the
// images, the region masks). glibc gives each freed block back to the kernel and page-faults a fresh
// one in at the next allocation, and that churn was half of measure()'s time (docs/performance.md).
// This keeps blocks under 32 MiB on the heap and freed memory in the process (up to 1 GiB beyond its
// use): the peak is reached in the first scenario anyway. Returns false where the C library refused.
bool keepFreedMemory();

}  // namespace sb
