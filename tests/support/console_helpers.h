#pragma once

#include <gtest/gtest.h>

#include "app/console/main_window.h"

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

}  // namespace needlesteer::test
