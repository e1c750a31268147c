#pragma once

#include <memory>

#include <QActionGroup>
#include <QMainWindow>

#include "app/console/camera_pipeline.h"
#include "app/console/console_calibration.h"
#include "app/console/console_files.h"
#include "app/console/console_parts.h"
#include "app/console/event_loop_probe.h"
#include "app/console/insertion_display.h"
#include "app/console/log_panel.h"
#include "app/console/notice_banner.h"
#include "app/console/procedure_controller.h"
#include "app/console/procedure_panel.h"
#include "app/console/slicer_publisher.h"
#include "widgets/calibration/calibration_wizard.h"
#include "widgets/common/scenario_document.h"
#include "widgets/plots/procedure_plots.h"
#include "widgets/view/plane_view.h"

class QLabel;
class QMenu;
class QToolButton;

namespace needlesteer::console {

// The operator console's main window. It only composes and wires: the scenario document and
// its files, the plane view and its tools, the procedure controller (planner, rig), what the
// console shows of it, the docked panels, the camera and its calibration, 3D Slicer and the
// run controls. The window layout persists in QSettings.
class MainWindow : public QMainWindow {
    Q_OBJECT

  public:
    // The console on the default configuration (simulated rig), with the paper-single-arc
    // example loaded.
    explicit MainWindow(QWidget* parent = nullptr);
    explicit MainWindow(ConsoleParts parts, QWidget* parent = nullptr);
    ~MainWindow() override;

    // Opens a scenario file; on error shows what is wrong and changes nothing. Returns
    // whether it was opened.
    bool openScenarioFile(const QString& path) { return files_->openScenarioFile(path); }
    bool saveScenarioFile(const QString& path) { return files_->saveScenarioFile(path); }
    void loadDefaultScenario() { files_->loadDefaultScenario(); }
    // Opens a recorded session in a review window (File > Open session); false with a
    // notice when the file is not a readable session.
    bool openSessionFile(const QString& path) { return files_->openSessionFile(path); }

    // The parts, for tests and the screenshot script.
    widgets::ScenarioDocument* document() { return &document_; }
    widgets::PlaneView* planeView() const { return view_; }
    ProcedureController* procedure() const { return procedure_; }
    ProcedurePanel* procedurePanel() const { return panel_; }
    LogPanel* logPanel() const { return log_; }
    NoticeBanner* noticeBanner() const { return banner_; }
    widgets::DutyCyclePlot* dutyCyclePlot() const { return dc_plot_; }
    widgets::InsertionErrorPlots* errorPlots() const { return error_plots_; }
    QAction* action(const QString& name) const;  // by object name: "plan", "start", "stop"...
    QToolButton* stopButton() const { return stop_button_; }
    CameraPipeline* camera() const { return camera_; }
    link::SlicerServer* slicerServer() const { return slicer_->server(); }
    ControllerLink* controllerLink() const { return parts_.link.get(); }
    // Tools > Calibrate camera: the wizard, non-modal to the procedure (the camera keeps
    // running). Returns the open wizard (the same one while it is open).
    widgets::CalibrationWizard* showCalibrationWizard() { return calibration_->show(); }
    const RigConfig& rigConfig() const { return *parts_.config; }
    // The simulated world the simulated camera films (null on a real rig): what the image
    // shows, for tests that play the operator looking at it.
    std::shared_ptr<SimulatedWorldHub> simulatedWorld() const { return parts_.world; }

  protected:
    void closeEvent(QCloseEvent* event) override;

  private:
    void buildView();
    void logStartup();
    void buildActions();
    void buildToolActions();
    void connectProcedure();
    void connectSessionRecord();
    void connectControllerLink();
    void updateRunControls();
    void onPhaseChanged(RunPhase phase, const QString& detail);
    void buildCamera();
    void onCameraFrame(const ProcessedFrame& frame);
    void updateCameraForPhase(RunPhase phase);
    void onNotice(NoticeBanner::Severity severity, const QString& key, const QString& what,
                  const QString& todo);
    void updateTitle();
    void showSettings();
    void showAbout();
    void restoreLayout();
    void saveLayout() const;
    QAction* makeAction(const QString& name, const QString& text, const QKeySequence& key,
                        const QString& tip);

    ConsoleParts parts_;
    widgets::ScenarioDocument document_;
    widgets::PlaneView* view_ = nullptr;
    NoticeBanner* banner_ = nullptr;
    ProcedureController* procedure_ = nullptr;
    ProcedurePanel* panel_ = nullptr;
    LogPanel* log_ = nullptr;
    widgets::DutyCyclePlot* dc_plot_ = nullptr;
    widgets::InsertionErrorPlots* error_plots_ = nullptr;
    EventLoopProbe* probe_ = nullptr;
    CameraPipeline* camera_ = nullptr;
    ConsoleFiles* files_ = nullptr;
    ConsoleCalibration* calibration_ = nullptr;
    SlicerPublisher* slicer_ = nullptr;
    InsertionDisplay* display_ = nullptr;
    QActionGroup* tool_group_ = nullptr;
    QToolButton* stop_button_ = nullptr;
    QLabel* rig_label_ = nullptr;
    QLabel* cursor_label_ = nullptr;
    QLabel* tool_label_ = nullptr;
    link::LinkState link_state_ = link::LinkState::Disconnected;  // last logged
    RunPhase last_phase_ = RunPhase::Editing;
};

}  // namespace needlesteer::console
