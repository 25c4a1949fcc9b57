// Heap allocations made so far by this process, for tests that prove a per-sample path
// allocates nothing. Defined only in the unit-test binary (allocation_count_test.cpp), which
// replaces the global operator new to count.
#pragma once

namespace aether::rt {

long long AllocationCount();

} // namespace aether::rt
