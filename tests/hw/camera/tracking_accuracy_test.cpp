#include <gtest/gtest.h>

#include "core/vision/tip_tracker.h"
#include "hw/camera/simulated_camera.h"
#include "hw/camera/simulated_pure_insertion.h"
#include "tests/hw/camera/sim_rig.h"

// Issue 5's accuracy requirement for automatic tip tracking, over full simulated
// insertions seen by the simulated webcam (tilted, blurred, noisy, drifting light, the
// needle passing through two shadows): position error median under 0.3 mm and 95th
// percentile under 0.6 mm, orientation error median under 2 degrees, and no tip reported
// when the needle is out of view.
namespace needlesteer::camera {
namespace {

struct Case {
    Configuration true_entry;
    Configuration planned_entry;  // what the operator marked
    double kappa_true;
    double kappa_planned;  // the plan's curvature: identified, never exact
};

TEST(TrackingAccuracy, FiveFullInsertionsMeetTheIssuesNumbers) {
    SimulatedCamera camera({}, phantomSceneFor(test::phantomScenario()));
    const test::CalibratedRig rig =
        test::calibrate(camera, phantomSceneFor(test::phantomScenario()));
    const Case cases[] = {
        {test::configuration(40.5, 5.0, 92.0), test::configuration(40.0, 5.0, 90.0), 0.0035, 0.004},
        {test::configuration(50.0, 3.0, 88.0), test::configuration(50.0, 3.5, 90.0), -0.005,
         -0.0045},
        {test::configuration(50.0, 6.0, 70.0), test::configuration(50.5, 6.0, 72.0), 0.008, 0.007},
        {test::configuration(60.0, 4.0, 95.0), test::configuration(60.0, 4.0, 95.0), -0.002,
         -0.0023},
        {test::configuration(45.0, 5.0, 90.0), test::configuration(44.0, 5.0, 93.0), 0.0, 0.001},
    };
    std::vector<double> position, angle;
    int expected = 0, found = 0, false_tips = 0;
    for (const Case& c : cases) {
        PureInsertionTruth truth;
        truth.entry = c.true_entry;
        truth.kappa_per_mm = c.kappa_true;
        truth.depth_mm = 125.0;
        truth.speed_mm_s = 45.0;  // 1.5 mm per frame at 30 fps
        const test::TrackedInsertion run =
            test::trackInsertion(camera, rig, truth, c.kappa_planned, c.planned_entry);
        position.insert(position.end(), run.position_error_mm.begin(), run.position_error_mm.end());
        angle.insert(angle.end(), run.angle_error_deg.begin(), run.angle_error_deg.end());
        expected += run.frames_expected;
        found += run.frames_found;
        false_tips += run.false_tips;
        EXPECT_GT(run.frames_found, 0.9 * run.frames_expected) << "kappa " << c.kappa_true;
    }
    const double median = test::percentile(position, 0.5);
    const double p95 = test::percentile(position, 0.95);
    const double angle_median = test::percentile(angle, 0.5);
    EXPECT_LT(median, 0.3);
    EXPECT_LT(p95, 0.6);
    EXPECT_LT(angle_median, 2.0);
    EXPECT_EQ(false_tips, 0);
    std::printf(
        "tracking over %d frames (%d with a tip): position median %.3f mm, p95 %.3f mm, "
        "orientation median %.2f deg, p95 %.2f deg\n",
        expected, found, median, p95, angle_median, test::percentile(angle, 0.95));
}

TEST(TrackingAccuracy, NoTipWhenTheNeedleIsOutOfView) {
    SimulatedCamera camera({}, phantomSceneFor(test::phantomScenario()));
    const test::CalibratedRig rig =
        test::calibrate(camera, phantomSceneFor(test::phantomScenario()));
    const vision::Rectifier rectifier(rig.rectification);
    vision::TipTracker tracker({}, rig.rectification.pxPerMm(),
                               test::configuration(40.0, 5.0, 90.0));
    cv::Mat rectified;
    // Before the insertion: the phantom, its obstacles, shadows, bubbles, noise — no needle.
    for (int k = 0; k < 30; ++k) {
        rectifier.rectify(camera.render(rig.scene, k / 30.0, k).image, rectified);
        EXPECT_FALSE(tracker.update(rectified, vision::InsertionPrior{0.0, 0.004}).found) << k;
    }
    // An insertion straight down that leaves the rectified area at y = 160 mm.
    PureInsertionTruth truth;
    truth.entry = test::configuration(40.0, 5.0, 90.0);
    truth.kappa_per_mm = 0.0;
    truth.depth_mm = 185.0;
    truth.speed_mm_s = 90.0;
    SimulatedPureInsertion insertion(camera, rig.scene, truth);
    int found_in_view = 0;
    while (!insertion.done()) {
        const SimulatedPureInsertion::Step step = insertion.next();
        rectifier.rectify(step.frame.image, rectified);
        const vision::TipEstimate e =
            tracker.update(rectified, vision::InsertionPrior{step.depth_increment_mm, 0.0});
        if (step.true_tip.position.y() > 158.0) {
            EXPECT_FALSE(e.found) << "a tip reported at depth " << step.depth_mm
                                  << " while the tip is outside the image";
        } else if (e.found) {
            ++found_in_view;
        }
    }
    EXPECT_GT(found_in_view, 40);
    // The needle is withdrawn out of sight: no tip, then the tracker says it is lost.
    vision::TipEstimate last;
    for (int k = 0; k < 12; ++k) {
        rectifier.rectify(camera.render(rig.scene, 10.0 + k / 30.0, 1000 + k).image, rectified);
        last = tracker.update(rectified, vision::InsertionPrior{0.0, 0.0});
        EXPECT_FALSE(last.found);
    }
    EXPECT_EQ(last.state, vision::TrackState::Lost);
    // The lights go out.
    rectifier.rectify(cv::Mat::zeros(720, 1280, CV_8UC3), rectified);
    EXPECT_FALSE(tracker.update(rectified, vision::InsertionPrior{}).found);
}

}  // namespace
}  // namespace needlesteer::camera
