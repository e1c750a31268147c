#include <gtest/gtest.h>

#include "core/vision/curvature_identification.h"
#include "hw/camera/simulated_camera.h"
#include "hw/camera/simulated_pure_insertion.h"
#include "tests/hw/camera/sim_rig.h"

// Issue 5's accuracy requirement for the curvature identification of section VI-A: from 5
// simulated pure insertions, filmed by the simulated webcam and tracked automatically,
// kappa_max within 3 % of the simulated truth.
namespace needlesteer::camera {
namespace {

TEST(CurvatureAccuracy, FivePureInsertionsGiveKappaMaxWithinThreePercent) {
    SimulatedCamera camera({}, phantomSceneFor(test::phantomScenario()));
    const test::CalibratedRig rig =
        test::calibrate(camera, phantomSceneFor(test::phantomScenario()));
    // The seed's needle-tissue pair: a natural curvature radius of about 250 mm.
    const double kappa_true = 0.004;
    const double entries_x[] = {30.0, 38.0, 46.0, 54.0, 62.0};
    std::vector<std::vector<Eigen::Vector2d>> trajectories;
    for (int i = 0; i < 5; ++i) {
        PureInsertionTruth truth;
        // The bevel's orientation and the entry are only approximately what was asked.
        truth.entry = test::configuration(entries_x[i] + 0.3 * (i - 2), 5.0, 90.0 + 0.8 * (i - 2));
        truth.kappa_per_mm = kappa_true;
        truth.depth_mm = 120.0;
        truth.speed_mm_s = 60.0;  // 2 mm per frame
        // Before the identification, the operator knows no curvature: the prior is straight.
        const test::TrackedInsertion run = test::trackInsertion(
            camera, rig, truth, 0.0, test::configuration(entries_x[i], 5.0, 90.0));
        ASSERT_GT(run.frames_found, 50) << "insertion " << i;
        trajectories.push_back(run.tracked_tips);
    }
    const vision::CurvatureIdentification id = vision::identifyCurvature(trajectories);
    ASSERT_TRUE(id.valid) << id.reason;
    EXPECT_EQ(id.used, 5);
    const double relative = std::abs(id.kappa_max_per_mm - kappa_true) / kappa_true;
    EXPECT_LT(relative, 0.03) << id.kappa_max_per_mm;
    for (const vision::InsertionArcFit& f : id.insertions) {
        EXPECT_FALSE(f.poor) << f.flag;
        EXPECT_LT(f.rms_residual_mm, 0.3);
        EXPECT_GT(f.kappa_per_mm, 0.0);
    }
    std::printf("kappa_max %.5f 1/mm (truth %.5f, %.2f %% off), std %.5f\n", id.kappa_max_per_mm,
                kappa_true, 100.0 * relative, id.std_per_mm);
}

}  // namespace
}  // namespace needlesteer::camera
