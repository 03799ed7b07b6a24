// SPDX-License-Identifier: Apache-2.0
// Bounded single-producer / single-consumer queue: the only way values cross from the I/O thread
// to the navigation thread and back. Lock-free (two atomic indices, acquire/release), storage
// allocated once at construction, so steady state never allocates. A full queue refuses the
// push (the producer counts the overflow) instead of stalling the producer.
#pragma once
#include <atomic>
#include <bit>
#include <cstddef>
#include <memory>
#include <new>
#include <optional>

namespace navd {

template <class T>
class SpscQueue {
 public:
  /// Capacity is rounded up to a power of two (at least 2).
  explicit SpscQueue(std::size_t capacity)
      : capacity_(std::bit_ceil(capacity < 2 ? std::size_t{2} : capacity)),
        mask_(capacity_ - 1),
        slots_(std::make_unique<T[]>(capacity_)) {}

  SpscQueue(const SpscQueue&) = delete;
  SpscQueue& operator=(const SpscQueue&) = delete;

  /// Producer only. False when full (the value is not queued).
  bool try_push(const T& v) {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_cache_ >= capacity_) {
      tail_cache_ = tail_.load(std::memory_order_acquire);
      if (head - tail_cache_ >= capacity_) return false;
    }
    slots_[head & mask_] = v;
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  /// Consumer only. The oldest value, or nothing when empty.
  std::optional<T> try_pop() {
    T out;
    if (!try_pop(out)) return std::nullopt;
    return out;
  }

  /// Consumer only; copies into `out` (no optional wrapper for large values).
  bool try_pop(T& out) {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_cache_) {
      head_cache_ = head_.load(std::memory_order_acquire);
      if (tail == head_cache_) return false;
    }
    out = slots_[tail & mask_];
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

  /// Approximate from either side.
  std::size_t size() const {
    return head_.load(std::memory_order_acquire) - tail_.load(std::memory_order_acquire);
  }
  std::size_t capacity() const { return capacity_; }

 private:
  static constexpr std::size_t kLine = 64;  // keep producer and consumer indices on separate lines
  const std::size_t capacity_;
  const std::size_t mask_;
  std::unique_ptr<T[]> slots_;
  alignas(kLine) std::atomic<std::size_t> head_{0};  // written by the producer
  std::size_t tail_cache_ = 0;                       // producer's copy of tail_
  alignas(kLine) std::atomic<std::size_t> tail_{0};  // written by the consumer
  std::size_t head_cache_ = 0;                       // consumer's copy of head_
};

}  // namespace navd
