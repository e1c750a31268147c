// The tracker's region of interest and the renders that give only it: a region of the
// simulated webcam's frame is, pixel for pixel, the whole frame's there (lens, light, noise and
// compression included); rectifying a region reads only its source pixels and writes what the
// whole rectification writes there; the tracker reads nothing outside its region, so a frame
// that is garbage elsewhere gives it the same tip.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include <opencv2/core.hpp>

#include "hw/camera/simulated_calibration.h"
#include "hw/camera/webcam_response.h"
#include "tests/hw/camera/sim_rig.h"

namespace needlesteer::camera {
namespace {

using test::calibrate;
using test::configuration;
using test::phantomScenario;

// The webcam of `needlesteer simulate`: lens distortion, exposure, light, noise, MJPEG.
SimulatedCamera simulateCamera() {
    return SimulatedCamera(simulatedCameraFor(phantomScenario(), 5, 30.0));
}

std::vector<Eigen::Vector2d> curvedNeedle(double depth_mm) {
    std::vector<Eigen::Vector2d> needle;
    for (double s = 0.0; s <= depth_mm; s += 0.5) {
        // An arc of radius 250 mm from (40, 5), heading +y and turning towards +x: its
        // signed curvature is -0.004 / mm (the heading angle falls).
        const double a = 0.004 * s;
        needle.emplace_back(40.0 + (1.0 - std::cos(a)) / 0.004, 5.0 + std::sin(a) / 0.004);
    }
    return needle;
}

// Fills everything of `image` outside `keep` with noise.
void garbleOutside(cv::Mat& image, const cv::Rect& keep, std::uint32_t seed) {
    cv::Mat noise(image.size(), image.type());
    cv::theRNG().state = seed;
    cv::randu(noise, cv::Scalar::all(0), cv::Scalar::all(256));
    image(keep).copyTo(noise(keep));
    image = noise;
}

TEST(RegionOfInterest, EveryPixelOfARegionIsTheWholeFramesPixel) {
    SimulatedCamera camera = simulateCamera();
    ASSERT_GT(camera.config().webcam.jpeg_quality, 0);
    ASSERT_TRUE(camera.trueLens().hasDistortion());
    PhantomScene scene = phantomSceneFor(phantomScenario());
    scene.needle_mm = curvedNeedle(80.0);
    const cv::Size size = camera.imageSize();
    // Odd offsets and sizes, regions on the frame's edges and corners, one pixel, the whole.
    const std::vector<cv::Rect> regions = {
        {301, 77, 203, 411}, {0, 0, 97, 65},      {size.width - 45, size.height - 33, 45, 33},
        {640, 0, 17, 720},   {555, 333, 1, 1},    {0, 300, size.width, 40},
        {16, 16, 32, 32},    {-50, -50, 100, 90}, {0, 0, size.width, size.height}};
    for (const std::int64_t index : {3, 41}) {
        const double t = index / 30.0;
        const cv::Mat whole = camera.render(scene, t, index).image;
        for (const cv::Rect& region : regions) {
            cv::Mat part(size, CV_8UC3, cv::Scalar::all(7));
            camera.render(scene, t, index, region, part);
            const cv::Rect inside = region & cv::Rect(cv::Point(0, 0), size);
            EXPECT_EQ(cv::norm(part(inside), whole(inside), cv::NORM_INF), 0.0)
                << "frame " << index << ", region " << region;
        }
    }
    // The test can fail: without the compression's widening to whole blocks, a region's
    // edge differs (the encoder's blocks would start at the region's corner).
    cv::Mat cut = camera.render(scene, 0.1, 3).image(cv::Rect(301, 77, 203, 411)).clone();
    std::vector<unsigned char> buffer;
    jpegRoundTrip(cut, camera.config().webcam.jpeg_quality, buffer);
    const cv::Mat whole = camera.render(scene, 0.1, 3).image;
    EXPECT_GT(cv::norm(cut, whole(cv::Rect(301, 77, 203, 411)), cv::NORM_INF), 0.0);
}

TEST(RegionOfInterest, ARectifiedRegionReadsOnlyItsSourcePixels) {
    SimulatedCamera camera = simulateCamera();
    const test::CalibratedRig rig = calibrate(camera, phantomSceneFor(phantomScenario()));
    const vision::Rectifier rectifier(rig.rectification);
    PhantomScene scene = rig.scene;
    scene.needle_mm = curvedNeedle(60.0);
    const cv::Mat frame = camera.render(scene, 0.5, 15).image;
    cv::Mat whole;
    rectifier.rectify(frame, whole);
    for (const cv::Rect& region :
         {cv::Rect(100, 20, 80, 260), cv::Rect(0, 0, 40, 40), cv::Rect(150, 500, 290, 140)}) {
        const cv::Rect source = rectifier.sourceRegion(region);
        ASSERT_FALSE(source.empty()) << region;
        // A 4 px/mm rectified region is about that many camera pixels: far from all of them.
        EXPECT_LT(source.area(), frame.size().area() / 4) << region;
        cv::Mat garbled = frame.clone();
        garbleOutside(garbled, source, 11);
        cv::Mat part(whole.size(), whole.type(), cv::Scalar::all(3));
        rectifier.rectify(garbled, part, region);
        EXPECT_EQ(cv::norm(part(region), whole(region), cv::NORM_INF), 0.0) << region;
        // Outside the region nothing was written.
        cv::Mat untouched = part.clone();
        whole(region).copyTo(untouched(region));
        cv::Mat expected(whole.size(), whole.type(), cv::Scalar::all(3));
        whole(region).copyTo(expected(region));
        EXPECT_EQ(cv::norm(untouched, expected, cv::NORM_INF), 0.0) << region;
    }
    // A region wholly outside the rectified image reads nothing.
    EXPECT_TRUE(rectifier.sourceRegion(cv::Rect(-100, -100, 50, 50)).empty());
}

// A tracked pure insertion, filmed by the simulate webcam, followed by two trackers: one
// given the whole frame, one a frame garbled outside the region the tracker asked for.
TEST(RegionOfInterest, TheTrackerReadsNothingOutsideItsRegion) {
    SimulatedCamera camera = simulateCamera();
    const test::CalibratedRig rig = calibrate(camera, phantomSceneFor(phantomScenario()));
    const vision::Rectifier rectifier(rig.rectification);
    const cv::Size size = rig.rectification.rectifiedSize();
    const Configuration entry = configuration(40.0, 5.0, 90.0);
    vision::TipTracker whole_tracker({}, rig.rectification.pxPerMm(), entry);
    vision::TipTracker region_tracker({}, rig.rectification.pxPerMm(), entry);
    PhantomScene scene = rig.scene;
    cv::Mat rectified;
    for (int k = 0; k < 3; ++k) {
        scene.needle_mm.clear();
        rectifier.rectify(camera.render(scene, -0.2 + k / 30.0, 1 + k).image, rectified);
        whole_tracker.addReferenceFrame(rectified);
        region_tracker.addReferenceFrame(rectified);
    }
    int tracked = 0;
    double last_fraction = 1.0;
    const double step_mm = 0.2;  // 6 mm/s at 30 frames/s
    for (int k = 0; k * step_mm <= 60.0; ++k) {
        const double depth = k * step_mm;
        scene.needle_mm = curvedNeedle(depth);
        rectifier.rectify(camera.render(scene, k / 30.0, 10 + k).image, rectified);
        const vision::InsertionPrior prior{k == 0 ? 0.0 : step_mm, -0.004};
        const cv::Rect region = region_tracker.regionOfInterest(prior, size);
        ASSERT_EQ(region, whole_tracker.regionOfInterest(prior, size)) << "frame " << k;
        cv::Mat garbled = rectified.clone();
        garbleOutside(garbled, region, static_cast<std::uint32_t>(k + 1));
        const vision::TipEstimate a = whole_tracker.update(rectified, prior);
        const vision::TipEstimate b = region_tracker.update(garbled, prior);
        EXPECT_EQ(b.region, region) << "frame " << k << ": the estimate says what it read";
        ASSERT_EQ(a.found, b.found) << "frame " << k << ": " << a.reason << " / " << b.reason;
        ASSERT_EQ(a.state, b.state) << "frame " << k;
        EXPECT_EQ(a.tip.position, b.tip.position) << "frame " << k;
        EXPECT_EQ(a.tip.angle_rad, b.tip.angle_rad) << "frame " << k;
        if (a.found && depth > 10.0) {
            ++tracked;
            const Eigen::Vector2d tip = curvedNeedle(depth).back();
            const Eigen::Vector2d px = tip * rig.rectification.pxPerMm();
            EXPECT_TRUE(
                region.contains(cv::Point(static_cast<int>(px.x()), static_cast<int>(px.y()))))
                << "frame " << k;
            last_fraction = static_cast<double>(region.area()) / size.area();
        }
    }
    std::printf("%d frames tracked; the last region is %.1f %% of the rectified frame\n", tracked,
                100.0 * last_fraction);
    EXPECT_GT(tracked, 230);  // of the 250 frames past 10 mm
    // 60 mm of needle, some 16 mm wide and 7 mm bent, in a 110 x 160 mm view.
    EXPECT_LT(last_fraction, 0.25);
}

// While searching, the tracker reads the whole frame: the needle may be anywhere.
TEST(RegionOfInterest, ASearchingTrackerReadsTheWholeFrame) {
    vision::TipTracker tracker({}, 4.0, configuration(40.0, 5.0, 90.0));
    EXPECT_EQ(tracker.regionOfInterest({0.1, 0.0}, {440, 640}), cv::Rect(0, 0, 440, 640));
    EXPECT_EQ(tracker.regionOfInterest({}, {440, 640}), cv::Rect(0, 0, 440, 640));
}

}  // namespace
}  // namespace needlesteer::camera
