// The calibration wizard in the console (see console_calibration.h).
#include "app/console/console_calibration.h"

#include <cmath>

#include "app/console/camera_pipeline.h"
#include "app/console/log_panel.h"
#include "core/session/session_files.h"
#include "widgets/common/scenario_document.h"

namespace needlesteer::console {

ConsoleCalibration::ConsoleCalibration(QWidget* window, CameraPipeline& camera, RigConfig& config,
                                       widgets::ScenarioDocument& document, LogPanel& log)
    : QObject(window),
      window_(window),
      camera_(camera),
      config_(config),
      document_(document),
      log_(log) {}

ConsoleCalibration::~ConsoleCalibration() = default;

widgets::CalibrationWizard* ConsoleCalibration::show() {
    if (wizard_) {
        wizard_->raise();
        wizard_->activateWindow();
        return wizard_;
    }
    rig_ = std::make_unique<ConsoleCalibrationRig>(camera_, config_, document_.scenario());
    const QString default_file = QString::fromStdString(
        config_.camera.calibration_file.empty()
            ? (defaultSessionFolder().parent_path() / "calibration.json").string()
            : config_.camera.calibration_file);
    auto* wizard = new widgets::CalibrationWizard(*rig_, default_file, window_);
    wizard->setAttribute(Qt::WA_DeleteOnClose);
    connect(&camera_, &CameraPipeline::rawFrameReady, wizard,
            &widgets::CalibrationWizard::setLiveFrame);
    connect(wizard, &widgets::CalibrationWizard::calibrationSaved, this,
            &ConsoleCalibration::apply);
    connect(wizard, &widgets::CalibrationWizard::bevelRollCorrected, this,
            &ConsoleCalibration::applyBevelRoll);
    wizard_ = wizard;
    wizard->show();
    return wizard;
}

void ConsoleCalibration::apply(const QString& file, const vision::CameraCalibration& calibration,
                               std::optional<double> kappa_max_per_mm) {
    camera_.useCalibration(calibration);
    log_.log(LogLevel::Info, tr("Calibration saved to %1 and in force: RMS %2 mm, %3 px/mm.")
                                 .arg(file)
                                 .arg(calibration.rms_error_mm, 0, 'f', 3)
                                 .arg(calibration.px_per_mm, 0, 'f', 1));
    if (config_.camera.source == CameraSource::Simulated) {
        // The simulated camera is aimed at each scenario's workspace anew: opening another
        // scenario re-aims and recalibrates it, so the file is not made the configured one.
        log_.log(LogLevel::Info, tr("Simulated camera: this calibration holds until another "
                                    "scenario is opened."));
    } else {
        config_.camera.calibration_file = file.toStdString();
    }
    if (kappa_max_per_mm && document_.setNeedleCurvature(*kappa_max_per_mm)) {
        log_.log(LogLevel::Info, tr("The scenario's natural curvature is now %1 1/mm (identified; "
                                    "Undo restores the previous value).")
                                     .arg(*kappa_max_per_mm, 0, 'g', 4));
    }
}

void ConsoleCalibration::applyBevelRoll(double correction_deg) {
    // The rolled insertions ran on top of the configured roll: the correction adds to it.
    const double roll = config_.needle.bevel_roll_deg + correction_deg;
    if (!(std::abs(roll) <= 45.0)) {
        log_.log(LogLevel::Warning,
                 tr("Bevel alignment: the needle roll would be %1 deg, beyond the 45 deg a "
                    "rig configuration takes; not stored. Remount the needle.")
                     .arg(roll, 0, 'f', 2));
        return;
    }
    config_.needle.bevel_roll_deg = roll;
    log_.log(LogLevel::Info, tr("Bevel alignment: the needle roll (needle.bevel_roll_deg) is now "
                                "%1 deg, in force from the next Start; save the settings to keep "
                                "it.")
                                 .arg(roll, 0, 'f', 2));
}

}  // namespace needlesteer::console
