#include "app/console/calibration_rig.h"

#include <QCoreApplication>
#include <QMetaObject>
#include <QtConcurrent/QtConcurrent>

#include "core/scenario/session_mounting.h"
#include "hw/camera/phantom_scene.h"
#include "hw/camera/pure_insertion_runs.h"
#include "hw/camera/simulated_calibration.h"

namespace needlesteer::console {

ConsoleCalibrationRig::ConsoleCalibrationRig(CameraPipeline& camera, const RigConfig& config,
                                             const Scenario& scenario)
    // The session's needle, mounted as every insertion of the session has it: the bevel
    // alignment measures the misalignment the insertions meet.
    : camera_(camera), config_(config), scenario_(sessionMounting(scenario)) {}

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
    runRolledPureInsertions(std::vector<double>(static_cast<std::size_t>(std::max(count, 0)), 0.0),
                            depth_mm, calibration, std::move(done));
}

void ConsoleCalibrationRig::runRolledPureInsertions(const std::vector<double>& roll_offsets_deg,
                                                    double depth_mm,
                                                    const vision::CameraCalibration& calibration,
                                                    TrajectoriesDone done) {
    const Scenario scenario = scenario_;
    const double fps = config_.camera.fps;
    // The holder's roll is the configured one plus each run's offset.
    std::vector<double> offsets = roll_offsets_deg;
    for (double& o : offsets) {
        o += config_.needle.bevel_roll_deg;
    }
    (void)QtConcurrent::run([scenario, fps, offsets, depth_mm, calibration, done] {
        std::vector<std::vector<Eigen::Vector2d>> trajectories;
        QString error;
        try {
            trajectories = simulatedPureInsertions(scenario, fps, offsets, depth_mm, calibration);
        } catch (const std::exception& e) {
            error = QString::fromStdString(e.what());
        }
        QMetaObject::invokeMethod(
            qApp, [done, trajectories, error] { done(trajectories, error); }, Qt::QueuedConnection);
    });
}

std::vector<std::vector<Eigen::Vector2d>> simulatedPureInsertions(
    const Scenario& scenario, double fps, const std::vector<double>& roll_offsets_deg,
    double depth_mm, const vision::CameraCalibration& calibration) {
    std::vector<std::vector<Eigen::Vector2d>> trajectories;
    for (camera::FilmedInsertion& f :
         camera::filmPureInsertions(scenario, fps, roll_offsets_deg, depth_mm, calibration)) {
        trajectories.push_back(std::move(f.tips_mm));
    }
    return trajectories;
}

}  // namespace needlesteer::console
