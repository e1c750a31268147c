#include "app/console/calibration_rig.h"

#include <QCoreApplication>
#include <QMetaObject>
#include <QtConcurrent/QtConcurrent>

#include "core/geometry/polygon.h"
#include "core/vision/plane_rectification.h"
#include "core/vision/tip_tracker.h"
#include "hw/camera/phantom_scene.h"
#include "hw/camera/simulated_calibration.h"
#include "hw/camera/simulated_camera.h"
#include "hw/camera/simulated_pure_insertion.h"

namespace needlesteer::console {

ConsoleCalibrationRig::ConsoleCalibrationRig(CameraPipeline& camera, const RigConfig& config,
                                             const Scenario& scenario)
    : camera_(camera), config_(config), scenario_(scenario) {}

QString ConsoleCalibrationRig::cameraId() const {
    switch (config_.camera.source) {
        case CameraSource::Simulated:
            return QStringLiteral("sim");
        case CameraSource::Device:
            return QString::fromStdString(config_.camera.device);
        case CameraSource::VideoFile:
            return QString::fromStdString(config_.camera.video_file);
    }
    return QStringLiteral("sim");
}

widgets::BoardSetup ConsoleCalibrationRig::suggestedBoard() const {
    widgets::BoardSetup setup;
    if (simulated()) {
        const camera::BoardPlacement board = camera::boardFor(scenario_.workspace);
        setup.spec = board.spec;
        setup.origin_mm = board.origin_mm;
    }
    return setup;
}

Eigen::Vector2d ConsoleCalibrationRig::rectifiedAreaMm() const {
    return camera::rectifiedAreaFor(scenario_.workspace, CameraWorker::kViewMarginMm);
}

QString ConsoleCalibrationRig::pureInsertionsUnavailable() const {
    if (!simulated()) {
        return QObject::tr(
            "Pure insertions are driven from the wizard on the simulated rig only. On "
            "this rig, record the tip of each pure insertion (needlesteer track) and run "
            "needlesteer identify-curvature on the trajectories.");
    }
    if (!scenario_.simulation) {
        return QObject::tr(
            "The scenario has no \"simulation\" block, so the simulated rig has no "
            "tissue to insert into.");
    }
    return {};
}

void ConsoleCalibrationRig::runPureInsertions(int count, double depth_mm,
                                              const vision::CameraCalibration& calibration,
                                              TrajectoriesDone done) {
    const Scenario scenario = scenario_;
    const double fps = config_.camera.fps;
    (void)QtConcurrent::run([scenario, fps, count, depth_mm, calibration, done] {
        std::vector<std::vector<Eigen::Vector2d>> trajectories;
        QString error;
        try {
            trajectories = simulatedPureInsertions(scenario, fps, count, depth_mm, calibration);
        } catch (const std::exception& e) {
            error = QString::fromStdString(e.what());
        }
        QMetaObject::invokeMethod(
            qApp, [done, trajectories, error] { done(trajectories, error); }, Qt::QueuedConnection);
    });
}

std::vector<std::vector<Eigen::Vector2d>> simulatedPureInsertions(
    const Scenario& scenario, double fps, int count, double depth_mm,
    const vision::CameraCalibration& calibration) {
    if (!scenario.simulation) {
        throw std::runtime_error("the scenario has no simulation block");
    }
    camera::SimulatedCamera camera(
        camera::simulatedCameraFor(scenario, scenario.simulation->seed, fps));
    const camera::PhantomScene phantom = camera::phantomSceneFor(scenario);
    const vision::Rectifier rectifier(calibration.rectification());
    const BoundingBox box = boundingBox(scenario.workspace.polygon);
    const Eigen::Vector2d lo = box.min, hi = box.max;
    const double kappa_true = std::abs(scenario.simulation->kappa_max_true_per_mm);
    const double kappa_planned = std::abs(scenario.needle.kappa_max_per_mm);
    std::vector<std::vector<Eigen::Vector2d>> trajectories;
    cv::Mat rectified;
    for (int i = 0; i < count; ++i) {
        // Entries across the top, 20% to 80% of the width; each bends towards the middle
        // (heading +y, a positive kappa turns towards -x).
        const double f = count == 1 ? 0.5 : 0.2 + 0.6 * i / (count - 1);
        camera::PureInsertionTruth truth;
        truth.entry.position = {lo.x() + f * (hi.x() - lo.x()), scenario.entry.position.y()};
        truth.entry.angle_rad = scenario.entry.angle_rad;
        const double side = truth.entry.position.x() < 0.5 * (lo.x() + hi.x()) ? -1.0 : 1.0;
        truth.kappa_per_mm = side * kappa_true;
        truth.depth_mm = depth_mm;
        camera::SimulatedPureInsertion insertion(camera, phantom, truth);
        vision::TipTracker tracker({}, calibration.px_per_mm, truth.entry);
        std::vector<Eigen::Vector2d> tips;
        while (!insertion.done()) {
            const camera::SimulatedPureInsertion::Step step = insertion.next();
            rectifier.rectify(step.frame.image, rectified);
            const vision::TipEstimate e = tracker.update(
                rectified, vision::InsertionPrior{step.depth_increment_mm, side * kappa_planned});
            if (e.found) {
                tips.push_back(e.tip.position);
            }
        }
        trajectories.push_back(std::move(tips));
    }
    return trajectories;
}

}  // namespace needlesteer::console
