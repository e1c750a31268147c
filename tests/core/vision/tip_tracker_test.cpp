#include "core/vision/tip_tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/common/angles.h"
#include "tests/core/vision/synthetic_images.h"

namespace needlesteer::vision {
namespace {

constexpr double kPxPerMm = 4.0;

Configuration entry() {
    Configuration q;
    q.position = {40.0, 5.0};
    q.angle_rad = degToRad(90.0);
    return q;
}

double percentile(std::vector<double> v, double p) {
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, static_cast<std::size_t>(p * v.size()))];
}

TEST(TipTracker, TracksAnInsertionWithTheInsertionModelAsPrior) {
    TipTracker tracker({}, kPxPerMm, entry());
    const double kappa_true = 0.0045;
    const double kappa_plan = 0.004;  // the plan's curvature is 11 % off
    std::vector<double> position_error, angle_error;
    int found = 0;
    EXPECT_EQ(tracker.state(), TrackState::Searching);
    for (int k = 0; k <= 100; ++k) {
        const double depth = 1.2 * k;
        const auto needle = test::arc(entry().position, entry().angle_rad, kappa_true, depth);
        const TipEstimate e = tracker.update(test::rectifiedPhantom(needle, kPxPerMm, 10 + k),
                                             InsertionPrior{k == 0 ? 0.0 : 1.2, kappa_plan});
        if (depth < 3.0) {
            EXPECT_FALSE(e.found) << "a tip at depth " << depth << " is too short to be seen";
            continue;
        }
        if (!e.found) {
            continue;
        }
        ++found;
        EXPECT_EQ(e.state, TrackState::Tracking);
        EXPECT_GT(e.confidence, 0.5);
        position_error.push_back((e.tip.position - needle.back()).norm());
        angle_error.push_back(std::abs(
            radToDeg(wrapAngle(e.tip.angle_rad - (entry().angle_rad + kappa_true * depth)))));
    }
    EXPECT_GE(found, 95);
    EXPECT_LT(percentile(position_error, 0.5), 0.1);
    EXPECT_LT(percentile(position_error, 0.95), 0.25);
    EXPECT_LT(percentile(angle_error, 0.5), 0.5);
}

TEST(TipTracker, TracksWithoutADepthPriorFromItsOwnSpeedEstimate) {
    TipTracker tracker({}, kPxPerMm, entry());
    int found = 0;
    double worst = 0.0;
    for (int k = 0; k <= 60; ++k) {
        const double depth = 1.5 * k;
        const auto needle = test::arc(entry().position, entry().angle_rad, 0.003, depth);
        const TipEstimate e = tracker.update(test::rectifiedPhantom(needle, kPxPerMm, 70 + k),
                                             InsertionPrior{});  // depth unknown
        if (e.found) {
            ++found;
            worst = std::max(worst, (e.tip.position - needle.back()).norm());
        }
    }
    EXPECT_GE(found, 57);
    EXPECT_LT(worst, 0.4);
}

TEST(TipTracker, ReportsLostInsteadOfGuessingWhenTheNeedleDisappears) {
    TipTrackerConfig config;
    config.misses_before_lost = 3;
    TipTracker tracker(config, kPxPerMm, entry());
    for (int k = 0; k <= 20; ++k) {
        const auto needle = test::arc(entry().position, entry().angle_rad, 0.0, 2.0 * k);
        tracker.update(test::rectifiedPhantom(needle, kPxPerMm, k), InsertionPrior{2.0, 0.0});
    }
    ASSERT_EQ(tracker.state(), TrackState::Tracking);
    // The needle is withdrawn (or the view is blocked): never a tip, and after a few
    // frames the state says lost.
    for (int k = 0; k < 10; ++k) {
        const TipEstimate e =
            tracker.update(test::rectifiedPhantom({}, kPxPerMm, 100 + k), InsertionPrior{2.0, 0.0});
        EXPECT_FALSE(e.found);
        EXPECT_FALSE(e.reason.empty());
        if (k >= 3) {
            EXPECT_EQ(e.state, TrackState::Lost);
        }
    }
    // When it comes back it is found again from the entry.
    const auto back = test::arc(entry().position, entry().angle_rad, 0.0, 30.0);
    const TipEstimate again =
        tracker.update(test::rectifiedPhantom(back, kPxPerMm, 200), InsertionPrior{});
    EXPECT_TRUE(again.found);
    EXPECT_EQ(again.state, TrackState::Tracking);
    EXPECT_LT((again.tip.position - back.back()).norm(), 0.2);
}

TEST(TipTracker, NeverReportsATipWithoutANeedleInView) {
    TipTracker tracker({}, kPxPerMm, entry());
    for (int k = 0; k < 30; ++k) {
        const TipEstimate e =
            tracker.update(test::rectifiedPhantom({}, kPxPerMm, 300 + k, {100.0, 150.0}, 6.0),
                           InsertionPrior{1.0, 0.004});
        EXPECT_FALSE(e.found);
        EXPECT_EQ(e.state, TrackState::Searching);
    }
    // Nor when the tip is beyond the image's edge.
    const auto through = test::arc(entry().position, entry().angle_rad, 0.0, 160.0);
    const TipEstimate e =
        tracker.update(test::rectifiedPhantom(through, kPxPerMm, 400), InsertionPrior{});
    EXPECT_FALSE(e.found);
}

TEST(TipTracker, RejectsADetectionTheInsertionModelCannotExplain) {
    TipTracker tracker({}, kPxPerMm, entry());
    for (int k = 0; k <= 25; ++k) {
        const auto needle = test::arc(entry().position, entry().angle_rad, 0.0, 2.0 * k);
        tracker.update(test::rectifiedPhantom(needle, kPxPerMm, 500 + k), InsertionPrior{2.0, 0.0});
    }
    // The robot reports 2 mm more, but the image shows the needle 15 mm shorter.
    const auto jumped = test::arc(entry().position, entry().angle_rad, 0.0, 37.0);
    const TipEstimate e =
        tracker.update(test::rectifiedPhantom(jumped, kPxPerMm, 600), InsertionPrior{2.0, 0.0});
    EXPECT_FALSE(e.found);
    EXPECT_NE(e.reason.find("inconsistent with the insertion model"), std::string::npos);
}

}  // namespace
}  // namespace needlesteer::vision
