#include <cmath>

#include <gtest/gtest.h>

#include "widgets/plots/decimated_series.h"

namespace needlesteer::widgets {
namespace {

TEST(DecimatedSeries, KeepsTheMinimumAndMaximumOfEveryBucket) {
    DecimatedSeries s(0.1, 1000);
    // 1 kHz for 0.25 s: a ramp with one spike at t = 0.05.
    for (int i = 0; i < 250; ++i) {
        const double t = i * 0.001;
        s.add(t, i == 50 ? 99.0 : t);
    }
    // Buckets [0, 0.1) and [0.1, 0.2) are complete; [0.2, 0.3) is still open.
    ASSERT_EQ(s.points().size(), 4u);
    EXPECT_DOUBLE_EQ(s.points()[0].x(), 0.0);
    EXPECT_DOUBLE_EQ(s.points()[0].y(), 0.0);
    EXPECT_DOUBLE_EQ(s.points()[1].x(), 0.05);
    EXPECT_DOUBLE_EQ(s.points()[1].y(), 99.0);  // the spike survives
    EXPECT_NEAR(s.points()[2].y(), 0.1, 1e-12);
    EXPECT_NEAR(s.points()[3].y(), 0.199, 1e-12);
    double low = 0.0;
    double high = 0.0;
    ASSERT_TRUE(s.valueRange(low, high));
    EXPECT_EQ(low, 0.0);
    EXPECT_EQ(high, 99.0);
}

TEST(DecimatedSeries, ASquareWaveKeepsBothLevelsInEveryBucket) {
    // omega of Fig. 9: 0 or omega_ref, switching every 0.3 s, sampled at 1 kHz.
    DecimatedSeries s(0.02, 100000);
    for (int i = 0; i < 3000; ++i) {
        const double t = i * 0.001;
        s.add(t, (static_cast<int>(t / 0.3) % 2) ? 360.0 : 0.0);
    }
    int high = 0;
    for (const QPointF& p : s.points()) {
        high += p.y() == 360.0 ? 1 : 0;
    }
    EXPECT_GT(high, 50);
    EXPECT_LE(s.points().size(), 2u * 150u);  // 2 points per 20 ms bucket at most
}

TEST(DecimatedSeries, TheDrawnPointCountStaysBoundedOverALongRun) {
    DecimatedSeries s(0.02, 2000);
    std::uint64_t rewrites = 0;
    std::uint64_t revision = s.revision();
    // 10 minutes at 1 kHz.
    for (int i = 0; i < 600000; ++i) {
        s.add(i * 0.001, std::sin(i * 0.001));
        if (s.revision() != revision) {
            ++rewrites;
            revision = s.revision();
        }
        ASSERT_LE(s.points().size(), 2001u);
    }
    EXPECT_GE(s.points().size(), 1000u);  // coarsening halves, never empties
    // Each rewrite doubles the bucket: log2(600 s / (0.02 s * 1000 buckets)) ~ 5 rewrites.
    EXPECT_LE(rewrites, 6u);
    EXPECT_GE(s.bucketSeconds(), 0.32);
}

TEST(DecimatedSeries, IgnoresNonFiniteAndOlderSamples) {
    DecimatedSeries s(0.01, 100);
    s.add(0.0, 1.0);
    s.add(0.005, std::nan(""));
    s.add(0.02, 2.0);
    s.add(0.01, 50.0);  // older than the last sample
    s.add(0.04, 3.0);
    double low = 0.0;
    double high = 0.0;
    ASSERT_TRUE(s.valueRange(low, high));
    EXPECT_EQ(high, 3.0);
    s.clear();
    EXPECT_FALSE(s.valueRange(low, high));
    EXPECT_TRUE(s.points().empty());
}

}  // namespace
}  // namespace needlesteer::widgets
