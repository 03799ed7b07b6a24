// SPDX-License-Identifier: Apache-2.0
// SpscQueue and TripleBuffer: ordering, bounds, and two threads hammering them.
#include <gtest/gtest.h>

#include <thread>

#include "daemon/core/spsc_queue.hpp"
#include "daemon/core/triple_buffer.hpp"

namespace {

TEST(SpscQueue, FifoAndBounded) {
  navd::SpscQueue<int> q(3);  // rounded up to 4
  EXPECT_EQ(q.capacity(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(q.try_push(i));
  EXPECT_FALSE(q.try_push(99));  // full: refused, not blocking
  for (int i = 0; i < 4; ++i) EXPECT_EQ(q.try_pop().value(), i);
  EXPECT_FALSE(q.try_pop().has_value());
}

TEST(SpscQueue, TwoThreadsKeepEveryValueInOrder) {
  navd::SpscQueue<std::uint64_t> q(64);
  constexpr std::uint64_t kN = 200000;
  std::thread producer([&] {
    for (std::uint64_t i = 0; i < kN;)
      if (q.try_push(i)) ++i;
  });
  std::uint64_t expect = 0;
  while (expect < kN) {
    std::uint64_t v;
    if (q.try_pop(v)) {
      ASSERT_EQ(v, expect);
      ++expect;
    }
  }
  producer.join();
}

struct Pair {
  std::uint64_t a = 0, b = 0;  // written together: a reader must never see them differ
};

TEST(TripleBuffer, ReaderSeesCompleteNewestValues) {
  navd::TripleBuffer<Pair> tb;
  constexpr std::uint64_t kN = 100000;
  std::thread writer([&] {
    for (std::uint64_t i = 1; i <= kN; ++i) {
      tb.back() = Pair{i, i};
      tb.publish();
    }
  });
  std::uint64_t last = 0;
  while (last < kN) {
    if (tb.update()) {
      const Pair& p = tb.front();
      ASSERT_EQ(p.a, p.b);
      ASSERT_GT(p.a, last);  // never older than what was seen
      last = p.a;
    }
  }
  writer.join();
}

}  // namespace
