#include "hw/rt/spsc_channel.h"

#include <gtest/gtest.h>

#include <thread>

namespace needlesteer {
namespace {

TEST(SpscChannel, KeepsOrderAndReportsFullWithoutBlocking) {
    SpscChannel<int, 8> channel;
    EXPECT_EQ(channel.capacity(), 7U);
    for (int i = 0; i < 7; ++i) {
        EXPECT_TRUE(channel.tryPush(i));
    }
    EXPECT_FALSE(channel.tryPush(99));
    EXPECT_EQ(channel.dropped(), 1U);
    for (int i = 0; i < 7; ++i) {
        ASSERT_EQ(channel.tryPop().value(), i);
    }
    EXPECT_FALSE(channel.tryPop().has_value());
}

TEST(SpscChannel, TransfersEveryItemAcrossThreadsInOrder) {
    SpscChannel<long, 1024> channel;
    constexpr long kCount = 200000;
    std::thread producer([&] {
        for (long i = 0; i < kCount; ++i) {
            while (!channel.tryPush(i)) {
                std::this_thread::yield();
            }
        }
    });
    long expected = 0;
    while (expected < kCount) {
        if (auto v = channel.tryPop()) {
            ASSERT_EQ(*v, expected);
            ++expected;
        }
    }
    producer.join();
    EXPECT_EQ(expected, kCount);
}

struct Pair {
    long a;
    long b;
};

TEST(LatestValue, ReaderSeesOnlyConsistentNewValues) {
    LatestValue<Pair> slot;
    unsigned seen = 0;
    EXPECT_FALSE(slot.readIfNew(seen).has_value());
    slot.publish({1, -1});
    auto v = slot.readIfNew(seen);
    ASSERT_TRUE(v.has_value());
    EXPECT_EQ(v->a, 1);
    EXPECT_FALSE(slot.readIfNew(seen).has_value());

    std::thread writer([&] {
        for (long i = 2; i < 50000; ++i) {
            slot.publish({i, -i});
        }
    });
    long last = 1;
    while (last < 49999) {
        if (auto p = slot.readIfNew(seen)) {
            ASSERT_EQ(p->a, -p->b);
            ASSERT_GE(p->a, last);
            last = p->a;
        }
    }
    writer.join();
}

}  // namespace
}  // namespace needlesteer
