#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <optional>
#include <type_traits>

// A bounded, lock-free, allocation-free single-producer/single-consumer ring buffer: the
// only way data crosses into and out of the control thread (docs/architecture.md, "Threads").
// Exactly one thread may call the producer side (tryPush) and one the consumer side (tryPop,
// drain). Capacity is a power of two; one slot is never used to tell full from empty.
namespace needlesteer {

template <typename T, std::size_t Capacity>
class SpscChannel {
    static_assert(std::is_trivially_copyable_v<T>, "channel items must be trivially copyable");
    static_assert(Capacity >= 2 && (Capacity & (Capacity - 1)) == 0,
                  "capacity must be a power of two");

  public:
    // Producer side. Returns false (and counts a drop) when the channel is full: the
    // producer never waits.
    bool tryPush(const T& item) noexcept {
        const std::size_t head = head_.load(std::memory_order_relaxed);
        const std::size_t next = (head + 1) & (Capacity - 1);
        if (next == tail_.load(std::memory_order_acquire)) {
            dropped_.fetch_add(1, std::memory_order_relaxed);
            return false;
        }
        slots_[head] = item;
        head_.store(next, std::memory_order_release);
        return true;
    }

    // Consumer side.
    std::optional<T> tryPop() noexcept {
        const std::size_t tail = tail_.load(std::memory_order_relaxed);
        if (tail == head_.load(std::memory_order_acquire)) {
            return std::nullopt;
        }
        T item = slots_[tail];
        tail_.store((tail + 1) & (Capacity - 1), std::memory_order_release);
        return item;
    }

    // Consumer side: pops everything available into `sink(const T&)`; returns the count.
    template <typename Sink>
    std::size_t drain(Sink&& sink) {
        std::size_t n = 0;
        while (auto item = tryPop()) {
            sink(*item);
            ++n;
        }
        return n;
    }

    // Either side: approximate, for statistics only.
    std::size_t sizeApprox() const noexcept {
        const std::size_t head = head_.load(std::memory_order_acquire);
        const std::size_t tail = tail_.load(std::memory_order_acquire);
        return (head - tail) & (Capacity - 1);
    }
    std::size_t dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }
    static constexpr std::size_t capacity() { return Capacity - 1; }

  private:
    // Head and tail on their own cache lines so producer and consumer do not false-share.
    alignas(64) std::atomic<std::size_t> head_{0};
    alignas(64) std::atomic<std::size_t> tail_{0};
    alignas(64) std::atomic<std::size_t> dropped_{0};
    std::array<T, Capacity> slots_{};
};

// The latest value wins: a single slot the producer overwrites (for references such as the
// current schedule, where only the newest matters). Lock-free with a sequence counter;
// the consumer reads a consistent copy or retries.
//
// The seqlock orders its data through the bytes themselves rather than through stand-alone
// fences: every byte is stored with release and loaded with acquire. A reader that sees any
// byte of a newer write therefore also sees that write's odd sequence number, and its
// closing check fails (Boehm, "Can seqlocks get along with programming language memory
// models?", 2012, the acquire-load variant). ThreadSanitizer models these orderings (it
// does not model fences), and on x86 both are plain moves, so it costs nothing there.
template <typename T>
class LatestValue {
    static_assert(std::is_trivially_copyable_v<T>, "values must be trivially copyable");

  public:
    void publish(const T& value) noexcept {
        const unsigned seq = seq_.load(std::memory_order_relaxed);  // one producer
        seq_.store(seq + 1, std::memory_order_relaxed);             // odd: writing
        copyIn(value);  // release stores: each publishes the odd number above
        seq_.store(seq + 2, std::memory_order_release);  // even: stable
    }

    // Returns the value if it changed since `last_seen` (updating it), else nullopt.
    std::optional<T> readIfNew(unsigned& last_seen) const noexcept {
        for (;;) {
            const unsigned before = seq_.load(std::memory_order_acquire);
            if (before == last_seen) {
                return std::nullopt;
            }
            if (before & 1U) {
                continue;  // a write is in progress
            }
            T copy = copyOut();  // acquire loads: a newer byte makes the check below fail
            if (seq_.load(std::memory_order_relaxed) == before) {
                last_seen = before;
                return copy;
            }
        }
    }

  private:
    // Byte-wise atomic copies keep the seqlock free of data races.
    void copyIn(const T& value) noexcept {
        const auto* src = reinterpret_cast<const unsigned char*>(&value);
        for (std::size_t i = 0; i < sizeof(T); ++i) {
            bytes_[i].store(src[i], std::memory_order_release);
        }
    }
    T copyOut() const noexcept {
        T value;
        auto* dst = reinterpret_cast<unsigned char*>(&value);
        for (std::size_t i = 0; i < sizeof(T); ++i) {
            dst[i] = bytes_[i].load(std::memory_order_acquire);
        }
        return value;
    }

    std::atomic<unsigned> seq_{0};
    std::array<std::atomic<unsigned char>, sizeof(T)> bytes_{};
};

}  // namespace needlesteer
