// bench_view: what one paint of the console's central view costs on the GUI thread (the target:
// "rendering a frame with overlays under 5 ms"). The view is the real PlaneView drawing the
// paper-single-arc scenario with a plan, earlier plans, the needle trace and both tips over
// the simulated camera's rectified frame (filmed, calibrated and rectified as the console's
// camera thread does), into an image in the painter's native 32-bit format, at the sizes the
// central view has in a 1440x900, a 1440x1237 (the README screenshots) and a 1920x1080
// window. Each case prints median, p90 and
// max over 300 paints; the view caches what changes only with the scenario and the plans, so
// the paint right after a replan (which rebuilds that layer) is measured on its own. Plain
// main, offscreen platform.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include <QApplication>
#include <QImage>
#include <QPainter>

#include "core/scenario/scenario_loader.h"
#include "core/vision/plane_rectification.h"
#include "hw/camera/phantom_scene.h"
#include "hw/camera/simulated_calibration.h"
#include "hw/camera/simulated_camera.h"
#include "widgets/calibration/frame_preview.h"
#include "widgets/common/scenario_document.h"
#include "widgets/view/plane_view.h"

namespace {

using Clock = std::chrono::steady_clock;
using namespace needlesteer;

constexpr double kViewMarginMm = 12.0;  // as app/console/camera_worker.h

// A circular arc of curvature `kappa` from `from`, `length_mm` long, sampled every `step_mm`.
widgets::Polyline arc(const Configuration& from, double kappa, double length_mm,
                      double step_mm = 1.0) {
    widgets::Polyline out;
    for (double s = 0.0; s <= length_mm; s += step_mm) {
        const double a = from.angle_rad + kappa * s;
        const Eigen::Vector2d p =
            std::abs(kappa) < 1e-9
                ? Eigen::Vector2d(from.position + s * Eigen::Vector2d(std::cos(a), std::sin(a)))
                : Eigen::Vector2d(from.position +
                                  Eigen::Vector2d(std::sin(a) - std::sin(from.angle_rad),
                                                  std::cos(from.angle_rad) - std::cos(a)) /
                                      kappa);
        out.push_back(p);
    }
    return out;
}

void report(const char* what, std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const auto at = [&](double p) {
        return v[std::min(v.size() - 1,
                          static_cast<std::size_t>(p * static_cast<double>(v.size())))];
    };
    std::printf("%-44s median %6.3f ms   p90 %6.3f ms   max %6.3f ms\n", what, at(0.5), at(0.9),
                v.back());
}

// `n` paints; with `replan`, each paint follows a new set of plans (the view's cached scene
// layer is rebuilt: the cost of the paint after a replan).
std::vector<double> paints(widgets::PlaneView& view, const QSize& size, int n,
                           const std::function<void()>& replan = {}) {
    QImage target(size, QImage::Format_RGB32);
    std::vector<double> out;
    for (int i = 0; i < n; ++i) {
        if (replan) {
            replan();
        }
        QPainter painter(&target);
        const auto t0 = Clock::now();
        view.render(painter, size);
        painter.end();
        out.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    if (std::getenv("QT_QPA_PLATFORM") == nullptr) {
        setenv("QT_QPA_PLATFORM", "offscreen", 1);
    }
    QApplication app(argc, argv);
    const Scenario scenario = loadScenarioFile(std::string(NEEDLESTEER_SOURCE_DIR) +
                                               "/resources/scenarios/paper-single-arc.json");

    // The camera image the console would show: filmed, calibrated, rectified.
    camera::SimulatedCamera camera(camera::simulatedCameraFor(scenario, 1, 30.0));
    const camera::PhantomScene phantom = camera::phantomSceneFor(scenario);
    camera::SimulatedCalibrationRequest request;
    request.board = camera::boardFor(scenario.workspace);
    request.rectified_size_mm = camera::rectifiedAreaFor(scenario.workspace, kViewMarginMm);
    const vision::CameraCalibration calibration =
        camera::calibrateSimulatedCamera(camera, phantom, request);
    const vision::Rectifier rectifier(calibration.rectification());
    cv::Mat rectified;
    rectifier.rectify(camera.render(phantom, 0.0, 0).image, rectified);
    const QImage frame = widgets::toQImage(rectified);

    widgets::ScenarioDocument document;
    document.reset(scenario, QString());
    widgets::PlaneView view(&document);
    const widgets::Polyline plan = arc(scenario.entry, scenario.needle.kappa_max_per_mm * 0.8, 140);
    view.setCurrentPlan(plan, true);
    const std::vector<widgets::Polyline> replanned_once = {
        arc(scenario.entry, scenario.needle.kappa_max_per_mm * 0.6, 140),
        arc(scenario.entry, scenario.needle.kappa_max_per_mm * 0.9, 140)};
    view.setEarlierPlans(replanned_once);
    // With automatic tracking a replan can come every millimetre: many superseded plans.
    std::vector<widgets::Polyline> replanned;
    for (int i = 0; i < 20; ++i) {
        replanned.push_back(
            arc(scenario.entry, scenario.needle.kappa_max_per_mm * (0.7 + 0.01 * i), 140, 4.0));
    }
    view.setNeedleTrace(widgets::Polyline(plan.begin(), plan.begin() + 70));
    Configuration tip;
    tip.position = plan[70];
    tip.angle_rad = scenario.entry.angle_rad + scenario.needle.kappa_max_per_mm * 0.8 * 70;
    view.setPredictedTip(tip);
    tip.position += Eigen::Vector2d(0.6, -0.4);
    view.setMeasuredTip(tip, true);

    std::printf("camera frame %dx%d at %.2f px/mm\n", frame.width(), frame.height(),
                calibration.px_per_mm);
    for (const QSize size : {QSize(1040, 820), QSize(930, 1030), QSize(1500, 1000)}) {
        view.resize(size);
        view.fitToScene();
        std::printf("view %dx%d at %.2f px/mm (%.2fx the camera's)\n", size.width(), size.height(),
                    view.viewTransform().scale(),
                    view.viewTransform().scale() / calibration.px_per_mm);
        view.clearCameraFrame();
        report("  overlays on the drawn phantom", paints(view, size, 300));
        view.setCameraFrame(frame, calibration.px_per_mm);
        report("  overlays on the camera frame", paints(view, size, 300));
        view.setEarlierPlans(replanned);
        report("  ... and 20 earlier plans (tracking)", paints(view, size, 300));
        report("  ... the paint after a replan",
               paints(view, size, 100, [&] { view.setEarlierPlans(replanned); }));
        view.setEarlierPlans(replanned_once);
    }
    return 0;
}
