#include "core/vision/latency_compensation.h"

#include <gtest/gtest.h>

#include <thread>

#include "core/common/angles.h"
#include "core/common/telemetry_history.h"

// Latency compensation: a frame is exposed 50-150 ms before it reaches the tracker; the
// robot's depth at the capture time comes from the telemetry history, and the tip seen
// then is carried forward to now along the insertion model.
namespace needlesteer::vision {
namespace {

// The unicycle of section II in closed form: the true tip after `depth` of a pure arc.
Configuration arcTip(const Configuration& entry, double kappa, double depth) {
    Configuration q;
    q.angle_rad = entry.angle_rad + kappa * depth;
    q.position =
        entry.position + Eigen::Vector2d(std::sin(q.angle_rad) - std::sin(entry.angle_rad),
                                         std::cos(entry.angle_rad) - std::cos(q.angle_rad)) /
                             kappa;
    return q;
}

TEST(TelemetryHistory, InterpolatesDepthAndHoldsTheDutyCycleInForce) {
    TelemetryHistory h(16);
    EXPECT_FALSE(h.at(0.0).has_value());
    for (int k = 0; k <= 10; ++k) {
        ASSERT_TRUE(h.record({0.01 * k, 0.1 * k, k < 5 ? 0.2 : 0.7, 1.0}));
    }
    const std::optional<TelemetryPoint> p = h.at(0.045);
    ASSERT_TRUE(p.has_value());
    EXPECT_NEAR(p->depth_mm, 0.45, 1e-12);
    EXPECT_DOUBLE_EQ(p->duty_cycle, 0.2);  // the sample at 0.04 s is in force
    EXPECT_DOUBLE_EQ(h.at(0.05)->duty_cycle, 0.7);
    EXPECT_DOUBLE_EQ(h.at(5.0)->depth_mm, 1.0);     // after the newest: held
    EXPECT_FALSE(h.record({0.05, 2.0, 0.0, 1.0}));  // time only moves forward
    // Fixed capacity: the oldest samples are gone, never reallocated.
    for (int k = 11; k < 40; ++k) {
        h.record({0.01 * k, 0.1 * k, 0.5, 1.0});
    }
    EXPECT_EQ(h.size(), 16U);
    EXPECT_FALSE(h.at(0.1).has_value());
    EXPECT_NEAR(h.at(0.355)->depth_mm, 3.55, 1e-9);
}

TEST(TelemetryHistory, ReadersSeeWholeSamplesWhileOneThreadWrites) {
    TelemetryHistory h(4096);
    std::atomic<bool> done{false};
    std::thread writer([&] {
        for (int k = 0; k < 2000000; ++k) {
            h.record({1e-3 * k, 2.0 * 1e-3 * k, 0.5, 1.0});
        }
        done = true;
    });
    long checked = 0;
    while (!done) {
        if (const auto newest = h.newest()) {
            const std::optional<TelemetryPoint> p = h.at(newest->t_s - 0.01);
            if (p) {
                // Every sample has depth = 2 t: a torn read would break it.
                EXPECT_NEAR(p->depth_mm, 2.0 * p->t_s, 1e-9);
                ++checked;
            }
        }
    }
    writer.join();
    EXPECT_GT(checked, 0);
}

TEST(LatencyCompensation, ATipSeen100MsLateIsPlacedWhereTheNeedleIsNow) {
    Configuration entry;
    entry.position = {50.0, 5.0};
    entry.angle_rad = degToRad(90.0);
    const double kappa_max = 0.004;
    const double duty_cycle = 0.25;  // kappa = 0.003 /mm
    const double kappa = kappa_max * (1.0 - duty_cycle);
    const double speed = 5.0;  // mm/s: 0.5 mm in 100 ms
    TelemetryHistory history(1024);
    for (int k = 0; k <= 2000; ++k) {  // the control loop's 1 kHz telemetry over 2 s
        const double t = 1e-3 * k;
        history.record({t, speed * t, duty_cycle, 1.0});
    }
    const double now = 2.0;
    const double capture = now - 0.1;
    const Configuration seen = arcTip(entry, kappa, speed * capture);  // what the frame shows
    const Configuration truth_now = arcTip(entry, kappa, speed * now);
    const std::optional<Configuration> carried =
        carryForward(seen, capture, now, history, kappa_max);
    ASSERT_TRUE(carried.has_value());
    EXPECT_GT((seen.position - truth_now.position).norm(), 0.49);  // uncompensated: 0.5 mm off
    EXPECT_LT((carried->position - truth_now.position).norm(), 1e-6);
    EXPECT_NEAR(carried->angle_rad, truth_now.angle_rad, 1e-9);
    // A frame older than the history reaches back is not guessed at.
    EXPECT_FALSE(carryForward(seen, 0.5, now, history, kappa_max).has_value());
}

TEST(LatencyCompensation, CarriesAcrossADutyCycleChange) {
    Configuration entry;
    entry.position = {0.0, 0.0};
    entry.angle_rad = 0.0;
    TelemetryHistory history(4096);
    // 1 mm/s; DC 0 (kappa_max) until 1.05 s, then DC 1 (straight), the bevel side +1.
    for (int k = 0; k <= 1200; ++k) {
        const double t = 1e-3 * k;
        history.record({t, t, t < 1.05 ? 0.0 : 1.0, 1.0});
    }
    const Configuration seen = arcTip(entry, 0.01, 1.0);
    const std::optional<Configuration> carried = carryForward(seen, 1.0, 1.2, history, 0.01);
    ASSERT_TRUE(carried.has_value());
    const Configuration bent = carryForward(seen, 0.05, 0.01);
    const Configuration expected = carryForward(bent, 0.15, 0.0);
    EXPECT_LT((carried->position - expected.position).norm(), 2e-3);
    EXPECT_NEAR(carried->angle_rad, expected.angle_rad, 1e-4);
}

}  // namespace
}  // namespace needlesteer::vision
