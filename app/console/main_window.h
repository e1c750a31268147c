#pragma once

#include <memory>

#include <QActionGroup>
#include <QMainWindow>
#include <QPointer>
#include <QTimer>

#include "app/console/calibration_rig.h"
#include "app/console/camera_pipeline.h"
#include "app/console/console_parts.h"
#include "app/console/event_loop_probe.h"
#include "app/console/log_panel.h"
#include "app/console/notice_banner.h"
#include "app/console/procedure_controller.h"
#include "app/console/procedure_panel.h"
#include "hw/link/slicer_server.h"
#include "widgets/calibration/calibration_wizard.h"
#include "widgets/common/scenario_document.h"
#include "widgets/plots/procedure_plots.h"
#include "widgets/view/plane_view.h"

class QLabel;
class QMenu;
class QToolButton;

namespace needlesteer::console {

// The operator console's main window. It only wires: the scenario document, the plane view
// and its tools, the procedure controller (planner, rig), the panels and the run controls.
// Window layout and recent files persist in QSettings.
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
    bool openScenarioFile(const QString& path);
    bool saveScenarioFile(const QString& path);
    void loadDefaultScenario();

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
    link::SlicerServer* slicerServer() const { return slicer_.get(); }
    ControllerLink* controllerLink() const { return parts_.link.get(); }
    // Tools > Calibrate camera: the wizard, non-modal to the procedure (the camera keeps
    // running). Returns the open wizard (the same one while it is open).
    widgets::CalibrationWizard* showCalibrationWizard();
    const RigConfig& rigConfig() const { return *parts_.config; }
    // The simulated world the simulated camera films (null on a real rig): what the image
    // shows, for tests that play the operator looking at it.
    std::shared_ptr<SimulatedWorldHub> simulatedWorld() const { return parts_.world; }

  protected:
    void closeEvent(QCloseEvent* event) override;

  private:
    void buildView();
    void buildDocks();
    void buildActions();
    void buildToolActions();
    void buildMenus();
    void buildToolBars();
    void connectProcedure();
    void connectSessionRecord();
    void connectControllerLink();
    void updateRunControls();
    void onPhaseChanged(RunPhase phase, const QString& detail);
    void onPlanChanged();
    void onTelemetry(const std::vector<TelemetrySample>& batch);
    void onFrame();
    void buildCamera();
    void buildSlicer();  // main_window_slicer.cpp
    void publishSlicerTarget();
    void publishSlicerFrame(const ProcessedFrame& frame);
    void updateSlicerPanel();
    void onCameraFrame(const ProcessedFrame& frame);
    void updateCameraForPhase(RunPhase phase);
    void applyCalibration(const QString& file, const vision::CameraCalibration& calibration,
                          std::optional<double> kappa_max_per_mm);
    void onNotice(NoticeBanner::Severity severity, const QString& key, const QString& what,
                  const QString& todo);
    void updateTitle();
    void openDialog();
    void openSessionDialog();

  public:
    // Opens a recorded session in a review window (File > Open session); false with a
    // message box when the file is not a readable session.
    bool openSessionFile(const QString& path);

  private:
    void saveDialog(bool ask_path);
    bool maybeDiscardChanges();
    void addRecentFile(const QString& path);
    void rebuildRecentMenu();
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
    std::unique_ptr<ConsoleCalibrationRig> calibration_rig_;
    QPointer<widgets::CalibrationWizard> calibration_wizard_;
    QActionGroup* tool_group_ = nullptr;
    QMenu* recent_menu_ = nullptr;
    QToolButton* stop_button_ = nullptr;
    QLabel* rig_label_ = nullptr;
    QLabel* cursor_label_ = nullptr;
    QLabel* tool_label_ = nullptr;
    QTimer frame_timer_;
    std::unique_ptr<link::SlicerServer> slicer_;  // 3D Slicer, when slicer.listen is set
    QString slicer_address_;
    QElapsedTimer slicer_frame_clock_;
    link::LinkState link_state_ = link::LinkState::Disconnected;  // last logged
    bool plots_dirty_ = false;
    std::uint64_t frame_count_ = 0;
    RunPhase last_phase_ = RunPhase::Editing;
};

}  // namespace needlesteer::console
