#pragma once

#include <gtest/gtest.h>

#include <optional>

#include "app/console/main_window.h"
#include "core/geometry/configuration.h"

// The console GUI tests' common opening: Plan, Start, and wait until the needle is in. The
// QTRY macros are GoogleTest assertions (qtry_gtest.h, forced into every Qt test): call these
// through ASSERT_NO_FATAL_FAILURE so that a failed step ends the test.
namespace needlesteer::test {

// The Plan action until a plan is in force, then Start; the insertion must have begun.
inline void planAndStart(console::MainWindow& window) {
    window.action("plan")->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(window.procedure()->phase() == console::RunPhase::Planned, 10000);
    window.action("start")->trigger();
    ASSERT_EQ(window.procedure()->phase(), console::RunPhase::Inserting)
        << window.noticeBanner()->text().toStdString();
}

// planAndStart, then wait until the insertion is deeper than `depth_mm`.
inline void insertBeyond(console::MainWindow& window, double depth_mm, int timeout_ms) {
    planAndStart(window);
    if (::testing::Test::HasFatalFailure()) {
        return;
    }
    QTRY_VERIFY_WITH_TIMEOUT(
        window.procedure()->digest().latest() &&
            window.procedure()->digest().latest()->insertion_depth_mm > depth_mm,
        timeout_ms);
}

// The tip as the (simulated) camera image shows it: what an operator looking at it would
// click. None on a real rig or before the first control cycle.
inline std::optional<Configuration> imageTip(const console::MainWindow& window) {
    const auto hub = window.simulatedWorld();
    const auto feed = hub ? hub->current() : nullptr;
    if (!feed) {
        return std::nullopt;
    }
    unsigned seen = 0;
    const auto truth = feed->truth.readIfNew(seen);
    if (!truth) {
        return std::nullopt;
    }
    return Configuration{{truth->tip_x_mm, truth->tip_y_mm}, truth->tip_angle_rad};
}

}  // namespace needlesteer::test
