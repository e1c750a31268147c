// MainWindow: its title, its layout, the rig configuration dialog and about.
#include <QMessageBox>
#include <QSettings>

#include "app/console/console_docks.h"
#include "app/console/main_window.h"
#include "app/console/settings_dialog.h"
#include "core/common/version.h"

namespace needlesteer::console {

void MainWindow::updateTitle() {
    setWindowTitle(files_->windowTitle());
}

void MainWindow::restoreLayout() {
    QSettings settings;
    if (!restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray())) {
        resizeToScreen(*this);
    }
    restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
}

void MainWindow::saveLayout() const {
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState());
}

void MainWindow::showSettings() {
    auto* dialog = new SettingsDialog(*parts_.config, parts_.config_path, this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(
        dialog, &SettingsDialog::applied, this,
        [this](const RigConfig& config, const QString& path) {
            const bool rig_changed =
                config.robot.backend != parts_.config->robot.backend ||
                config.robot.controller_address != parts_.config->robot.controller_address ||
                config.robot.controller_token_file != parts_.config->robot.controller_token_file ||
                config.slicer.listen != parts_.config->slicer.listen;
            *parts_.config = config;  // the next Start builds the rig from it
            procedure_->setCameraStallPolicy(config.camera.stall_policy);
            if (rig_changed) {
                log_->log(LogLevel::Warning,
                          tr("The robot backend, the controller link and the 3D Slicer server are "
                             "set up when the console starts: restart the console to use the new "
                             "ones."));
            }
            if (!path.isEmpty()) {
                parts_.config_path = path;
            }
            dc_plot_->setOmegaRef(config.duty_cycle.omega_ref_deg_s);
            log_->log(LogLevel::Info,
                      tr("Rig configuration applied%1; it takes effect at the next Start.")
                          .arg(path.isEmpty() ? QString() : tr(" and saved to %1").arg(path)));
        });
    dialog->open();
}

void MainWindow::showAbout() {
    QMessageBox::about(this, tr("About needlesteer"),
                       tr("<b>needlesteer %1</b><p>Operator console for robot-assisted 2D needle "
                          "steering by duty-cycling, after Bernardes et al., <i>Semi-automatic "
                          "needle steering system with robotic manipulator</i>.</p>")
                           .arg(kVersion));
}

}  // namespace needlesteer::console
