// SPDX-License-Identifier: Apache-2.0
// The one counting global operator new of the tests: a binary that links the navd_counting_new
// library counts every heap allocation of every thread. Take differences around the code
// under test.
#pragma once
#include <cstdint>

namespace test_support {

/// Heap allocations (operator new, all forms) since the program started.
std::uint64_t heap_allocations();

}  // namespace test_support
