// MainWindow: scenario files, recent files, window layout, settings and about.
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>

#include "app/console/main_window.h"
#include "app/console/scenario_files.h"
#include "app/console/settings_dialog.h"
#include "core/common/version.h"
#include "core/session/session_error.h"
#include "core/session/session_replay.h"
#include "widgets/review/replay_clock.h"
#include "widgets/review/review_window.h"

namespace needlesteer::console {

namespace {

constexpr int kMaxRecentFiles = 8;
const char* const kRecentKey = "files/recent";
const char* const kLastDirKey = "files/lastDirectory";

void showFileError(QWidget* parent, const QString& title, const QString& text,
                   const QString& detail) {
    // Window-modal but not blocking: the console keeps running (and Stop keeps working)
    // while the operator reads it.
    auto* box = new QMessageBox(QMessageBox::Warning, title, text, QMessageBox::Ok, parent);
    box->setObjectName(QStringLiteral("fileErrorBox"));
    box->setInformativeText(detail);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
}

}  // namespace

void MainWindow::loadDefaultScenario() {
    const ScenarioLoad load = loadScenario(QString::fromLatin1(kDefaultScenarioResource));
    if (!load.ok) {
        log_->log(LogLevel::Error, tr("The built-in example did not load: %1").arg(load.error));
        return;
    }
    document_.reset(load.scenario, QString());
    log_->log(LogLevel::Info,
              tr("Opened the example '%1'.").arg(QString::fromStdString(load.scenario.name)));
    updateTitle();
}

bool MainWindow::openScenarioFile(const QString& path) {
    if (procedure_->insertionUnderway()) {
        statusBar()->showMessage(
            tr("Finish or reset the insertion before opening another scenario."), 8000);
        return false;
    }
    const ScenarioLoad load = loadScenario(path);
    if (!load.ok) {
        log_->log(LogLevel::Error, tr("Not opened: %1").arg(load.error));
        showFileError(
            this, tr("Scenario not opened"),
            tr("%1 is not a valid scenario; nothing was changed.").arg(QFileInfo(path).fileName()),
            load.error + tr("\n\nFix the file (docs/scenario-format.md) or open another one."));
        return false;
    }
    document_.reset(load.scenario, path);
    addRecentFile(path);
    QSettings().setValue(QString::fromLatin1(kLastDirKey), QFileInfo(path).absolutePath());
    log_->log(LogLevel::Info, tr("Opened %1.").arg(path));
    updateTitle();
    return true;
}

bool MainWindow::saveScenarioFile(const QString& path) {
    const QString error = saveScenario(document_.scenario(), path);
    if (!error.isEmpty()) {
        log_->log(LogLevel::Error, tr("Not saved: %1").arg(error));
        showFileError(this, tr("Scenario not saved"), tr("The scenario was not saved."), error);
        return false;
    }
    document_.markSaved(path);
    addRecentFile(path);
    log_->log(LogLevel::Info, tr("Saved %1.").arg(path));
    updateTitle();
    return true;
}

void MainWindow::openDialog() {
    if (!maybeDiscardChanges()) {
        return;
    }
    const QString dir = QSettings().value(QString::fromLatin1(kLastDirKey)).toString();
    const QString path = QFileDialog::getOpenFileName(this, tr("Open scenario"), dir,
                                                      tr("Scenarios (*.json);;All files (*)"));
    if (!path.isEmpty()) {
        openScenarioFile(path);
    }
}

void MainWindow::openSessionDialog() {
    const QString dir = QString::fromStdString(procedure_->sessionFolder().string());
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Open session"), dir, tr("Sessions (*.nsession.sqlite);;All files (*)"));
    if (!path.isEmpty()) {
        openSessionFile(path);
    }
}

bool MainWindow::openSessionFile(const QString& path) {
    std::unique_ptr<SessionReplay> replay;
    try {
        replay = std::make_unique<SessionReplay>(path.toStdString());
    } catch (const SessionError& e) {
        log_->log(LogLevel::Error,
                  tr("Cannot open the session: %1").arg(QString::fromUtf8(e.what())));
        onNotice(NoticeBanner::Severity::Warning, QStringLiteral("open-session"),
                 tr("Cannot open the session: %1").arg(QString::fromUtf8(e.what())),
                 tr("Choose a session recorded by needlesteer (.nsession.sqlite)."));
        return false;
    }
    for (const std::string& warning : replay->warnings()) {
        log_->log(LogLevel::Warning,
                  tr("Session %1: %2").arg(path, QString::fromStdString(warning)));
    }
    // The clock and its ticker live as long as the window: children created after the
    // window's own widgets, so they are deleted after them.
    auto* clock = new review::ReplayClock();
    auto* window = new review::ReviewWindow(std::move(replay), *clock);
    clock->setParent(window);
    new review::ReplayTicker(*clock, 33, window);
    window->setAttribute(Qt::WA_DeleteOnClose);
    window->show();
    log_->log(LogLevel::Info, tr("Reviewing %1.").arg(path));
    return true;
}

void MainWindow::saveDialog(bool ask_path) {
    QString path = document_.filePath();
    if (ask_path || path.isEmpty() || path.startsWith(QLatin1Char(':'))) {
        const QString dir = QSettings().value(QString::fromLatin1(kLastDirKey)).toString();
        const QString name =
            QString::fromStdString(document_.scenario().name) + QStringLiteral(".json");
        path = QFileDialog::getSaveFileName(
            this, tr("Save scenario"), dir + QLatin1Char('/') + name, tr("Scenarios (*.json)"));
        if (path.isEmpty()) {
            return;
        }
    }
    saveScenarioFile(path);
}

bool MainWindow::maybeDiscardChanges() {
    if (!document_.isModified()) {
        return true;
    }
    const auto answer =
        QMessageBox::question(this, tr("Unsaved changes"),
                              tr("The scenario has changes that are not saved. Discard them?"),
                              QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Cancel);
    return answer == QMessageBox::Discard;
}

void MainWindow::addRecentFile(const QString& path) {
    QSettings settings;
    QStringList files = settings.value(QString::fromLatin1(kRecentKey)).toStringList();
    const QString absolute = QFileInfo(path).absoluteFilePath();
    files.removeAll(absolute);
    files.prepend(absolute);
    while (files.size() > kMaxRecentFiles) {
        files.removeLast();
    }
    settings.setValue(QString::fromLatin1(kRecentKey), files);
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
    recent_menu_->clear();
    const QStringList files = QSettings().value(QString::fromLatin1(kRecentKey)).toStringList();
    for (const QString& f : files) {
        QAction* a = recent_menu_->addAction(QFileInfo(f).fileName());
        a->setToolTip(f);
        a->setStatusTip(f);
        connect(a, &QAction::triggered, this, [this, f] {
            if (maybeDiscardChanges()) {
                openScenarioFile(f);
            }
        });
    }
    recent_menu_->setEnabled(!files.isEmpty());
}

void MainWindow::updateTitle() {
    const QString name = document_.filePath().isEmpty()
                             ? QString::fromStdString(document_.scenario().name) + tr(" (example)")
                             : QFileInfo(document_.filePath()).fileName();
    setWindowTitle(
        tr("%1%2 — needlesteer %3 operator console")
            .arg(name, document_.isModified() ? QStringLiteral(" *") : QString(), kVersion));
}

void MainWindow::restoreLayout() {
    QSettings settings;
    if (!restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray())) {
        resize(1440, 900);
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
