#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include "app/console/camera_worker.h"
#include "app/console/log_panel.h"
#include "app/console/notice_banner.h"
#include "app/console/operator_journal.h"
#include "app/console/planner_worker.h"
#include "app/console/telemetry_digest.h"
#include "core/control/steering_rig.h"
#include "core/procedure/procedure_runner.h"
#include "core/procedure/run_state.h"
#include "hw/recording/insertion_recording.h"
#include "widgets/common/scenario_document.h"

namespace needlesteer::console {

using needlesteer::RunAction;
using needlesteer::RunPhase;

// The console's adapter of the insertion procedure (core/procedure: the supervisor and its
// runner, the same code `needlesteer simulate` runs). It turns the operator's buttons and
// clicks, the document's edits, the camera's frames and the planner thread's answers into
// steps of the procedure, on its own timer and on every event, and the procedure's actions
// into signals the window shows, the session recording and the log. The policy -- when to
// replan, when to stop, what the watchdogs do -- is the supervisor's, not this class's.
class ProcedureController : public QObject {
    Q_OBJECT

  public:
    // Builds the rig for one insertion of `scenario` (the simulated rig reads its
    // `simulation` truth; a real rig ignores it). Null with `error` when it cannot.
    using RigFactory =
        std::function<std::unique_ptr<SteeringRig>(const Scenario& scenario, std::string& error)>;
    // The procedure's clock, seconds. The console's is the wall clock since construction;
    // a test may give simulated time (and step the procedure itself, setTimerEnabled(false)).
    using Clock = std::function<double()>;

    static constexpr int kEarlierPlansKept = 12;

    ProcedureController(widgets::ScenarioDocument* document,
                        std::unique_ptr<PlanningBackend> planner, RigFactory rig_factory,
                        QObject* parent = nullptr, ProcedurePolicy policy = {});
    // The same on a planner port of the caller's (the simulator's, in simulated time), on
    // the caller's clock.
    ProcedureController(widgets::ScenarioDocument* document, PlannerPort& planner,
                        RigFactory rig_factory, Clock clock, QObject* parent = nullptr,
                        ProcedurePolicy policy = {});
    ~ProcedureController() override;

    // The procedure's own timer (ProcedurePolicy::step_period_s); on by default.
    void setTimerEnabled(bool on);

    const InsertionSupervisor& supervisor() const { return runner_->supervisor(); }
    RunPhase phase() const { return supervisor().phase(); }
    bool can(RunAction action) const { return supervisor().can(action); }
    bool insertionUnderway() const { return supervisor().insertionUnderway(); }
    const std::optional<PlanOutcome>& currentPlan() const { return supervisor().currentPlan(); }
    const std::vector<PlanOutcome>& earlierPlans() const { return earlier_plans_; }
    const TelemetryDigest& digest() const { return digest_; }
    int replans() const { return supervisor().replans(); }
    int tipUpdates() const { return supervisor().tipUpdates(); }
    int trackedFrames() const { return supervisor().trackedFrames(); }
    std::optional<Configuration> measuredTip() const { return supervisor().measuredTip(); }
    double curvatureRatio() const { return supervisor().curvatureRatio(); }
    Configuration estimatedTip() const { return supervisor().estimatedTip(); }
    std::optional<double> distanceToTarget() const { return supervisor().distanceToTarget(); }
    bool automaticTracking() const { return supervisor().automaticTracking(); }
    bool replanPending() const { return supervisor().replanPending(); }
    bool plannerAvailable() const { return true; }
    SteeringRig* rig() const { return runner_->rig(); }
    // What the insertion model predicts now, for the tracker's prior.
    TrackingPrior trackingPrior() const;
    static QString scenarioProblem(const Scenario& scenario) {
        return QString::fromStdString(InsertionSupervisor::scenarioProblem(scenario));
    }

    // Where each insertion's session is written (InsertionRecording::defaultFolder()).
    void setSessionFolder(const std::filesystem::path& folder) { session_folder_ = folder; }
    const std::filesystem::path& sessionFolder() const { return session_folder_; }
    // The session being recorded, or null between insertions.
    const InsertionRecording* recording() const { return recording_.get(); }
    // The camera calibration in force (none without a camera): recorded with the session.
    void setCameraCalibration(const std::optional<vision::CameraCalibration>& calibration) {
        calibration_ = calibration;
    }
    // What a camera that stops sending frames does to the insertion (camera.stall_policy).
    void setCameraStallPolicy(CameraStallPolicy policy) { runner_->setCameraStallPolicy(policy); }
    // What waits for the next insertion's session (tests).
    const OperatorJournal& journal() const { return journal_; }

  public slots:
    void plan();
    void start();
    void pause();
    void resume();
    void stop();
    void reset();
    void correctTip(const needlesteer::Configuration& tip);
    void onScenarioChanged(needlesteer::widgets::ScenarioPart part);
    void setAutomaticTracking(bool on);
    // A frame from the camera thread: recorded during an insertion; its tracked tip feeds the
    // procedure when automatic tracking is on.
    void onCameraFrame(const needlesteer::console::ProcessedFrame& frame);
    // One step of the procedure now, with nothing new but the time (the timer's).
    void tick();
    // A click, tool edit or log line of the console (its t_s is ignored): into the session
    // of the insertion being recorded, at the session's time, or else kept in the journal
    // for the next insertion's session.
    void noteOperatorEvent(needlesteer::SessionEvent event);

  signals:
    void phaseChanged(needlesteer::RunPhase phase, const QString& detail);
    void planChanged();
    void telemetryBatch(const std::vector<needlesteer::TelemetrySample>& batch);
    void tipCorrectionApplied(double t_s, const needlesteer::Configuration& tip);
    // The tracker's tip of the latest frame (shown whether or not tracking feeds the plan),
    // or none when the tracker does not see the needle.
    void trackedTip(const std::optional<needlesteer::Configuration>& tip, const QString& state);
    void automaticTrackingChanged(bool on);
    void notice(needlesteer::console::NoticeBanner::Severity severity, const QString& key,
                const QString& what_happened, const QString& what_to_do);
    void noticeCleared(const QString& key);
    // An insertion's session has been written (ok) or its recording failed.
    void sessionSaved(const QString& file, bool ok);
    void logMessage(needlesteer::console::LogLevel level, const QString& text);

  private:
    ProcedureController(widgets::ScenarioDocument* document, std::unique_ptr<PlannerThread> owned,
                        PlannerPort* port, RigFactory rig_factory, Clock clock, QObject* parent,
                        ProcedurePolicy policy);
    void stepNow(std::vector<OperatorCommand> commands = {},
                 std::optional<ScenarioEdit> edit = std::nullopt,
                 std::vector<FrameObservation> frames = {});
    void command(OperatorCommand::Kind kind) { stepNow({OperatorCommand::of(kind)}); }
    void apply(const SupervisorAction& action);
    void onPlanChanged();
    // procedure_recording.cpp
    void beginRecording();
    void endRecording(const std::string& reason, std::optional<double> final_error_mm);
    void log(LogLevel level, const QString& text) { emit logMessage(level, text); }

    widgets::ScenarioDocument* document_;
    RigFactory rig_factory_;
    std::unique_ptr<PlannerThread> planner_thread_;  // when it is the console's own
    std::unique_ptr<ProcedureRunner> runner_;
    QElapsedTimer wall_;
    Clock clock_;
    QTimer timer_;

    std::unique_ptr<InsertionRecording> recording_;
    OperatorJournal journal_;  // clicks, edits and log lines between insertions
    std::optional<vision::CameraCalibration> calibration_;
    std::filesystem::path session_folder_ = InsertionRecording::defaultFolder();
    TelemetryDigest digest_;
    std::optional<PlanOutcome> shown_plan_;  // the plan the window last drew
    std::vector<PlanOutcome> earlier_plans_;
};

}  // namespace needlesteer::console

Q_DECLARE_METATYPE(needlesteer::RunPhase)
