#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "core/vision/plane_rectification.h"
#include "core/vision/tip_tracker.h"
#include "hw/camera/simulated_camera.h"
#include "hw/camera/simulated_pure_insertion.h"
#include "hw/camera/webcam_response.h"
#include "tests/hw/camera/sim_rig.h"

// The vision on simulated webcam material: a barrel lens (k1 = -0.30), auto-exposure and
// white-balance drift, the shaft's highlight, bubbles and earlier tracks in the gel, MJPEG,
// calibrated from flat board views only. The targets: metric error across the whole
// rectified field under 0.1 mm; tip position median under 0.3 mm, p95 under 0.6 mm, a tip
// in at least 95 % of the frames.
namespace needlesteer::camera {
namespace {

SimulatedCameraConfig barrelWebcam() {
    SimulatedCameraConfig config;
    config.webcam.k1 = -0.30;
    config.seed = 11;  // not the seed the renderer was tuned on
    return config;
}

struct FieldError {
    double worst_mm = 0.0, rms_mm = 0.0;
};

// Every 2 mm of the rectified field (110 x 160 mm): where the calibration puts the pixel the
// camera really shows a plane point at, against the point.
FieldError fieldError(const SimulatedCamera& camera, const vision::PlaneRectification& r) {
    FieldError e;
    double sum = 0.0;
    int n = 0;
    for (double x = 0.0; x <= 110.0; x += 2.0) {
        for (double y = 0.0; y <= 160.0; y += 2.0) {
            const Eigen::Vector2d plane(x, y);
            const double d = (r.imageToPlane(camera.truePixelOf(plane)) - plane).norm();
            e.worst_mm = std::max(e.worst_mm, d);
            sum += d * d;
            ++n;
        }
    }
    e.rms_mm = std::sqrt(sum / n);
    return e;
}

TEST(WebcamAccuracy, MetricErrorAcrossTheFieldFromFlatViewsUnderATenthOfAMillimetre) {
    SimulatedCamera camera(barrelWebcam(), phantomSceneFor(test::phantomScenario()));
    const test::CalibratedRig rig =
        test::calibrate(camera, phantomSceneFor(test::phantomScenario()));
    const FieldError e = fieldError(camera, rig.rectification);
    EXPECT_LT(e.worst_mm, 0.1);
    // The homography alone, on the same view, is off by the distortion.
    vision::PlaneCalibrationOptions pinhole;
    pinhole.lens = vision::LensModel::None;
    pinhole.max_rms_mm = 5.0;
    pinhole.board_origin_mm = rig.scene.chessboard.origin_mm;
    PhantomScene board = rig.scene;
    board.show_chessboard = true;
    const vision::ChessboardDetection d =
        vision::detectChessboard(camera.render(board, 0.0, 0).image, board.chessboard.spec);
    ASSERT_TRUE(d.found);
    const vision::PlaneCalibration h =
        vision::calibratePlane({d.corners}, board.chessboard.spec, camera.imageSize(), pinhole);
    ASSERT_TRUE(h.accepted()) << h.reason;
    const FieldError without = fieldError(
        camera,
        vision::PlaneRectification(h.image_to_plane, camera.imageSize(), 4.0, {110.0, 160.0}));
    EXPECT_GT(without.worst_mm, 0.5);
    std::printf(
        "k1 -0.30 webcam, one flat board view: fitted k1 %.4f k2 %.4f p1 %.5f p2 %.5f; field "
        "error worst %.4f mm, rms %.4f mm (the homography alone: worst %.3f mm, rms %.3f mm)\n",
        rig.calibration.camera.k1, rig.calibration.camera.k2, rig.calibration.camera.p1,
        rig.calibration.camera.p2, e.worst_mm, e.rms_mm, without.worst_mm, without.rms_mm);
}

TEST(WebcamAccuracy, TipTrackingMeetsTheIdealCamerasNumbers) {
    SimulatedCamera camera(barrelWebcam(), phantomSceneFor(test::phantomScenario()));
    const test::CalibratedRig rig =
        test::calibrate(camera, phantomSceneFor(test::phantomScenario()));
    struct Case {
        Configuration true_entry, planned_entry;
        double kappa_true, kappa_planned;
    };
    const Case cases[] = {
        {test::configuration(30.5, 5.0, 88.0), test::configuration(30.0, 5.0, 90.0), 0.004, 0.0045},
        {test::configuration(55.0, 3.0, 93.0), test::configuration(55.0, 3.5, 90.0), -0.006,
         -0.0055},
        {test::configuration(45.0, 6.0, 75.0), test::configuration(45.5, 6.0, 77.0), 0.007, 0.0065},
        {test::configuration(65.0, 4.0, 98.0), test::configuration(65.0, 4.0, 97.0), -0.003,
         -0.0026},
        {test::configuration(50.0, 5.0, 90.0), test::configuration(49.0, 5.0, 92.0), 0.0005,
         0.0015},
    };
    std::vector<double> position;
    int expected = 0, found = 0, false_tips = 0;
    for (const Case& c : cases) {
        PureInsertionTruth truth;
        truth.entry = c.true_entry;
        truth.kappa_per_mm = c.kappa_true;
        truth.depth_mm = 125.0;
        truth.speed_mm_s = 45.0;
        const test::TrackedInsertion run =
            test::trackInsertion(camera, rig, truth, c.kappa_planned, c.planned_entry);
        position.insert(position.end(), run.position_error_mm.begin(), run.position_error_mm.end());
        expected += run.frames_expected;
        found += run.frames_found;
        false_tips += run.false_tips;
    }
    const double median = test::percentile(position, 0.5);
    const double p95 = test::percentile(position, 0.95);
    EXPECT_LT(median, 0.3);
    EXPECT_LT(p95, 0.6);
    EXPECT_GE(found, 0.95 * expected);
    EXPECT_EQ(false_tips, 0);
    std::printf(
        "k1 -0.30 webcam tracking over %d frames: found in %.1f %%, position median %.3f mm, p95 "
        "%.3f mm\n",
        expected, 100.0 * found / expected, median, p95);
}

TEST(WebcamAccuracy, TrackingBesideAnOldNeedleTrackFollowsTheNewNeedle) {
    // A fresh track of an earlier insertion 1.2 mm beside the new needle's path, from the
    // same entry region, as dark as a faint needle: the tracker must follow the needle.
    PhantomScene scene = phantomSceneFor(test::phantomScenario());
    const Configuration entry = test::configuration(45.0, 5.0, 90.0);
    const double kappa = 0.004;
    Configuration beside = entry;
    beside.position.x() += 1.2;
    scene.old_tracks = {arcPolyline(beside, kappa * 0.8, 115.0, 1.0)};
    scene.old_track_contrast = 0.25;
    SimulatedCamera camera(barrelWebcam(), scene);
    test::CalibratedRig rig = test::calibrate(camera, scene);
    PureInsertionTruth truth;
    truth.entry = entry;
    truth.kappa_per_mm = kappa;
    truth.depth_mm = 110.0;
    truth.speed_mm_s = 30.0;
    const vision::Rectifier rectifier(rig.rectification);
    for (const bool with_reference : {false, true}) {
        vision::TipTracker tracker({}, rig.rectification.pxPerMm(), entry);
        cv::Mat rectified;
        if (with_reference) {
            for (int k = 0; k < 4; ++k) {
                rectifier.rectify(camera.render(rig.scene, -1.0 + k / 30.0, 900 + k).image,
                                  rectified);
                tracker.addReferenceFrame(rectified);
            }
        }
        SimulatedPureInsertion insertion(camera, rig.scene, truth);
        int found = 0, frames = 0;
        double worst = 0.0;
        while (!insertion.done()) {
            const SimulatedPureInsertion::Step step = insertion.next();
            rectifier.rectify(step.frame.image, rectified);
            const vision::TipEstimate e =
                tracker.update(rectified, vision::InsertionPrior{step.depth_increment_mm, kappa});
            if (step.depth_mm < 5.0) {
                continue;
            }
            ++frames;
            if (e.found) {
                ++found;
                worst = std::max(worst, (e.tip.position - step.true_tip.position).norm());
            }
        }
        // The reference image is what makes it reliable: the old track cancels in the ratio
        // to it. Without it the track beside the needle costs some frames, never a wrong tip.
        EXPECT_GE(found, (with_reference ? 0.95 : 0.85) * frames)
            << (with_reference ? "with" : "without") << " reference";
        // Never on the old track, 1.2 mm away and bending apart.
        EXPECT_LT(worst, 0.6) << (with_reference ? "with" : "without") << " reference";
        std::printf("beside an old track, %s reference: a tip in %d of %d frames, worst %.3f mm\n",
                    with_reference ? "with" : "without", found, frames, worst);
    }
}

TEST(WebcamAccuracy, FramesArriveTheirLatencyAfterTheirExposure) {
    SimulatedCameraConfig config;
    config.webcam.latency_ms = 100.0;
    config.webcam.latency_jitter_ms = 10.0;
    double sum = 0.0;
    for (int k = 0; k < 2000; ++k) {
        const double l = frameLatencyS(config.webcam, 3, k);
        EXPECT_GE(l, 0.0);
        sum += l;
    }
    EXPECT_NEAR(sum / 2000.0, 0.100, 0.002);
    // Real-time frames are stamped with their exposure and handed over no earlier than
    // their latency after it.
    config.real_time = true;
    config.webcam.latency_jitter_ms = 0.0;
    config.camera.image_size = {320, 180};
    SimulatedCamera camera(config, PhantomScene{});
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < 3; ++k) {
        const GrabResult g = camera.grab();
        ASSERT_TRUE(g.ok());
        EXPECT_DOUBLE_EQ(g.frame.t_s, k / config.fps);
        const double waited =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        EXPECT_GE(waited, g.frame.t_s + 0.1 - 0.002);
    }
}

// A real-time frame shows the world of its exposure: the exposure hook (where the console
// hands the camera the needle of that instant) runs at the frame's capture instant, and the
// frame arrives its latency later, so frames are exposed while earlier ones are in flight.
TEST(WebcamAccuracy, RealTimeFramesAreExposedBeforeTheyArrive) {
    SimulatedCameraConfig config;
    config.real_time = true;
    config.webcam.latency_ms = 100.0;
    config.webcam.latency_jitter_ms = 0.0;
    config.camera.image_size = {320, 180};
    SimulatedCamera camera(config, PhantomScene{});
    std::vector<double> exposures_s;  // steady_clock, when the hook ran
    camera.setExposureHook([&] {
        exposures_s.push_back(
            std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
                .count());
    });
    for (int k = 0; k < 6; ++k) {
        const GrabResult g = camera.grab();
        ASSERT_TRUE(g.ok());
        const double arrived_s =
            std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
                .count();
        ASSERT_TRUE(std::isfinite(g.frame.steady_s));
        // Exposed 100 ms before it arrived, at an instant the hook ran (to scheduling slack).
        EXPECT_GE(arrived_s - g.frame.steady_s, 0.100 - 0.002);
        double nearest = 1e9;
        for (double e : exposures_s) {
            nearest = std::min(nearest, std::abs(e - g.frame.steady_s));
        }
        EXPECT_LT(nearest, 0.02) << "frame " << g.frame.index;
        // 100 ms of latency at 30 fps: the frames of the next 100 ms were exposed already
        // (three of them, unless the machine was too slow to render them all).
        EXPECT_GE(exposures_s.size(), static_cast<std::size_t>(k + 2));
    }
    // A new mean latency takes effect from the next exposure on.
    camera.setLatencyMs(40.0);
    EXPECT_NEAR(camera.latencyOf(1000), 0.040, 1e-12);
    camera.setLatencyMs(std::nan(""));  // refused: the last one stays
    EXPECT_NEAR(camera.latencyOf(1000), 0.040, 1e-12);
}

}  // namespace
}  // namespace needlesteer::camera
