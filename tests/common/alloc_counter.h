#pragma once
// Counts global operator new calls in the test binary that links alloc_counter.cc, to prove that
// real-time update() paths do not allocate.

namespace omniumi::testing {

long AllocationCount();

}  // namespace omniumi::testing
