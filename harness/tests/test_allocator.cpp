// The allocator policy the shadowbench binary sets: glibc accepts both values (it refuses an mmap
// threshold above its maximum, silently but for the return value).
#include "shadowbench/harness/allocator.h"

#include <gtest/gtest.h>

TEST(Allocator, GlibcAcceptsThePolicy) { EXPECT_TRUE(sb::keepFreedMemory()); }
