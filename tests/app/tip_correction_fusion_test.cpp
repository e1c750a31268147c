// An operator's tip correction in the console (section VI-B): the clicked position is taken as
// it is, the dragged heading is fused with the chord from the last known point and the turn
// commanded since (core/needle/click_heading_fusion.h), as `needlesteer simulate --feedback
// operator` does. The needle here follows its plan, so the model tip's heading is the truth
// the fused heading should come back to.
#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>

#include "app/console/main_window.h"
#include "core/common/angles.h"
#include "tests/support/console_helpers.h"
#include "widgets/common/core_metatypes.h"

namespace needlesteer::console {
namespace {

TEST(TipCorrectionFusion, ADraggedHeadingTenDegreesOffIsPulledBackByThePathSinceTheEntry) {
    QStandardPaths::setTestModeEnabled(true);
    RigConfig config;
    config.robot.simulation_speed = 25.0;
    auto window = std::make_unique<MainWindow>(composeConsole(config, QString()));
    window->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
    const auto sessions =
        std::filesystem::temp_directory_path() /
        ("needlesteer-fusion-test-" + std::to_string(QCoreApplication::applicationPid()));
    window->procedure()->setSessionFolder(sessions);
    ASSERT_NO_FATAL_FAILURE(test::insertBeyond(*window, 30.0, 60000));

    const TelemetrySample s = *window->procedure()->digest().latest();
    Configuration dragged;
    dragged.position = {s.model_tip_x_mm, s.model_tip_y_mm};
    dragged.angle_rad = s.model_tip_angle_rad + degToRad(10.0);
    QSignalSpy applied(window->procedure(), &ProcedureController::tipCorrectionApplied);
    window->procedure()->correctTip(dragged);
    ASSERT_EQ(applied.count(), 1);
    const auto tip = applied.at(0).at(1).value<Configuration>();
    EXPECT_EQ(tip.position, dragged.position);
    // At 30 mm the chord's heading is good to about sqrt(2) 0.5 / 30 rad (1.4 degrees)
    // against the drag's 3: the fusion keeps a fifth of the drag's error, 2 degrees.
    const double off_deg = radToDeg(wrapAngle(tip.angle_rad - s.model_tip_angle_rad));
    std::printf("dragged 10.0 deg off, applied %.2f deg off\n", off_deg);
    EXPECT_GT(off_deg, 0.5);
    EXPECT_LT(off_deg, 3.0);
    ASSERT_TRUE(window->procedure()->measuredTip().has_value());
    EXPECT_DOUBLE_EQ(window->procedure()->measuredTip()->angle_rad, tip.angle_rad);

    window->procedure()->stop();
    window->document()->markSaved(QString());
    window.reset();
    std::filesystem::remove_all(sessions);
}

}  // namespace
}  // namespace needlesteer::console
