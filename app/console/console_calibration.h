#pragma once

#include <memory>
#include <optional>

#include <QObject>
#include <QPointer>
#include <QString>

#include "app/console/calibration_rig.h"
#include "core/vision/camera_calibration.h"
#include "hw/config/rig_config.h"
#include "widgets/calibration/calibration_wizard.h"

class QWidget;

namespace needlesteer::widgets {
class ScenarioDocument;
}

namespace needlesteer::console {

class CameraPipeline;
class LogPanel;

// Tools > Calibrate camera: the calibration wizard over the console's camera thread,
// non-modal to the procedure (the camera keeps running), and what a saved calibration changes
// -- the camera's rectification at once, the configured calibration file (on a real camera),
// and the scenario's natural curvature when the wizard identified one (undoable), and the
// rig's needle roll when the wizard aligned the bevel (the next Start uses it).
class ConsoleCalibration : public QObject {
    Q_OBJECT

  public:
    ConsoleCalibration(QWidget* window, CameraPipeline& camera, RigConfig& config,
                       widgets::ScenarioDocument& document, LogPanel& log);
    ~ConsoleCalibration() override;

    // The open wizard, raised (the same one while it is open), or a new one.
    widgets::CalibrationWizard* show();

  private:
    void apply(const QString& file, const vision::CameraCalibration& calibration,
               std::optional<double> kappa_max_per_mm);
    void applyBevelRoll(double correction_deg);

    QWidget* window_;
    CameraPipeline& camera_;
    RigConfig& config_;
    widgets::ScenarioDocument& document_;
    LogPanel& log_;
    std::unique_ptr<ConsoleCalibrationRig> rig_;
    QPointer<widgets::CalibrationWizard> wizard_;
};

}  // namespace needlesteer::console
