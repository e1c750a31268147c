// MainWindow's camera: the camera thread's rectified frames as the central view, the tracked
// tip on it, and the automatic tracking switch.
#include <QAction>
#include <QImage>
#include <QStatusBar>

#include "app/console/main_window.h"
#include "widgets/calibration/frame_preview.h"

namespace needlesteer::console {

void MainWindow::buildCamera() {
    camera_ = new CameraPipeline(parts_.config->camera, parts_.world, this);
    panel_->setCamera(tr("opening…"));
    panel_->setTracking(tr("off"));
    connect(camera_, &CameraPipeline::opened, this, [this](const QString& description) {
        const auto& c = *camera_->calibration();
        const QString text = tr("%1, %2×%3, %4 px/mm (RMS %5 mm)")
                                 .arg(description)
                                 .arg(c.image_size.width)
                                 .arg(c.image_size.height)
                                 .arg(c.px_per_mm, 0, 'f', 1)
                                 .arg(c.rms_error_mm, 0, 'f', 2);
        panel_->setCamera(text);
        procedure_->setCameraCalibration(c);  // recorded with each insertion's session
        log_->log(LogLevel::Info, tr("Camera %1.").arg(text));
        if (banner_->currentKey() == QLatin1String("camera")) {
            banner_->dismiss();
        }
    });
    connect(
        camera_, &CameraPipeline::failed, this, [this](const QString& what, const QString& todo) {
            if (!camera_->isOpen()) {
                panel_->setCamera(tr("not available"));
                procedure_->setCameraCalibration(std::nullopt);
            }  // else a refused new calibration: the one in force stays
            log_->log(LogLevel::Warning, what);
            banner_->show(NoticeBanner::Severity::Warning, QStringLiteral("camera"), what, todo);
        });
    connect(camera_, &CameraPipeline::frameReady, this, &MainWindow::onCameraFrame);
    connect(procedure_, &ProcedureController::trackedTip, this,
            [this](const std::optional<Configuration>& tip, const QString& state) {
                panel_->setTracking(
                    procedure_->automaticTracking() ? state : tr("%1 (shown only)").arg(state));
                if (tip) {
                    view_->setMeasuredTip(tip, true);
                }
            });
    connect(&document_, &widgets::ScenarioDocument::changed, this,
            [this](widgets::ScenarioPart part) {
                // A new scenario is a new phantom on the bench: the simulated camera films it.
                if (part == widgets::ScenarioPart::Whole) {
                    camera_->open(document_.scenario());
                }
            });

    auto* calibrate =
        makeAction(QStringLiteral("calibrate"), tr("&Calibrate camera…"), QKeySequence(),
                   tr("Chessboard rectification, resolution and the needle's natural "
                      "curvature"));
    calibration_ = new ConsoleCalibration(this, *camera_, *parts_.config, document_, *log_);
    connect(calibrate, &QAction::triggered, calibration_, [this] { calibration_->show(); });

    auto* tracking = makeAction(QStringLiteral("tracking"), tr("Automatic tip tracking"),
                                QKeySequence(tr("Ctrl+T")),
                                tr("Let the camera find the tip and adapt the plan, instead of "
                                   "clicking it"));
    tracking->setIconText(tr("Auto-track"));
    tracking->setCheckable(true);
    tracking->setChecked(parts_.config->camera.tip_tracking == TipTracking::Automatic);
    procedure_->setAutomaticTracking(tracking->isChecked());
    connect(tracking, &QAction::toggled, procedure_, &ProcedureController::setAutomaticTracking);
    connect(procedure_, &ProcedureController::automaticTrackingChanged, this,
            [this, tracking](bool on) {
                tracking->setChecked(on);
                panel_->setTracking(on ? tr("on") : tr("off"));
            });
}

void MainWindow::onCameraFrame(const ProcessedFrame& frame) {
    if (!frame.rectified.empty()) {
        view_->setCameraFrame(widgets::toQImage(frame.rectified), frame.px_per_mm);
    }
    view_->setTrackerRegion(frame.tracked ? frame.tracker_region_mm : std::nullopt);
    slicer_->publishFrame(frame);
    procedure_->onCameraFrame(frame);
}

// Phase changes the camera thread must know: a new insertion restarts the tracker at the
// entry; at the end it stops tracking.
void MainWindow::updateCameraForPhase(RunPhase phase) {
    if (phase == RunPhase::Inserting && last_phase_ == RunPhase::Planned) {
        camera_->beginInsertion(document_.scenario().entry,
                                document_.scenario().needle.kappa_max_per_mm);
    } else if (!procedure_->insertionUnderway() && last_phase_ != phase) {
        camera_->endInsertion();
    }
}

}  // namespace needlesteer::console
