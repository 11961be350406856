#include "shadowbench/harness/allocator.h"

#include <malloc.h>

namespace sb {

bool keepFreedMemory() {
  // 32 MiB is glibc's largest mmap threshold on 64-bit (DEFAULT_MMAP_THRESHOLD_MAX); a 1080p RGB float
  // image is 24 MiB. Setting either turns off glibc's own adjustment of both.
  const bool mmap = mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024) == 1;
  const bool trim = mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024) == 1;
  return mmap && trim;
}

}  // namespace sb
