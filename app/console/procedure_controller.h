#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include <QElapsedTimer>
#include <QObject>

#include "app/console/camera_worker.h"
#include "app/console/insertion_recording.h"
#include "app/console/log_panel.h"
#include "app/console/notice_banner.h"
#include "app/console/operator_journal.h"
#include "app/console/plan_types.h"
#include "app/console/planner_worker.h"
#include "app/console/rig_config.h"
#include "app/console/rig_session.h"
#include "app/console/run_state.h"
#include "app/console/telemetry_digest.h"
#include "core/needle/click_heading_fusion.h"
#include "core/needle/curvature_ratio_estimator.h"
#include "core/planning/replan_trigger.h"
#include "widgets/common/scenario_document.h"

namespace needlesteer::console {

// The insertion procedure of the seed (sections IV and VI-A): plan from the entry, insert
// following the duty-cycle schedule, and replan adaptively after every tip correction or
// workspace change. It owns the run state, the planner thread and the rig session, and
// tells the window what to show through signals; it draws nothing itself.
class ProcedureController : public QObject {
    Q_OBJECT

  public:
    // Builds the rig for one insertion of `scenario` (the simulated rig reads its
    // `simulation` truth; a real rig ignores it). Null with `error` when it cannot.
    using RigFactory =
        std::function<std::unique_ptr<RigSession>(const Scenario& scenario, std::string& error)>;

    static constexpr int kEarlierPlansKept = 12;

    ProcedureController(widgets::ScenarioDocument* document,
                        std::unique_ptr<PlanningBackend> planner, RigFactory rig_factory,
                        QObject* parent = nullptr);
    ~ProcedureController() override;

    RunPhase phase() const { return state_.phase(); }
    bool can(RunAction action) const;
    bool insertionUnderway() const { return state_.insertionUnderway(); }
    const std::optional<PlanOutcome>& currentPlan() const { return current_plan_; }
    const std::vector<PlanOutcome>& earlierPlans() const { return earlier_plans_; }
    const TelemetryDigest& digest() const { return digest_; }
    int replans() const { return replans_; }
    int tipUpdates() const { return tip_updates_; }
    std::optional<Configuration> measuredTip() const { return measured_tip_; }
    // The fitted ratio of achieved to identified curvature in force (1 until tracking fits it).
    double curvatureRatio() const { return curvature_fit_.ratioInForce(); }
    // The best estimate of the tip now: the model tip of the control loop, else the entry.
    Configuration estimatedTip() const;
    std::optional<double> distanceToTarget() const;
    RigSession* rig() const { return rig_.get(); }
    // Where each insertion's session is written (InsertionRecording::defaultFolder()).
    void setSessionFolder(const std::filesystem::path& folder) { session_folder_ = folder; }
    const std::filesystem::path& sessionFolder() const { return session_folder_; }
    // The session being recorded, or null between insertions.
    const InsertionRecording* recording() const { return recording_.get(); }
    bool plannerAvailable() const { return planner_ != nullptr; }
    bool replanPending() const { return planner_ != nullptr && planner_->busy(); }

    // Automatic tip tracking (procedure_tracking.cpp): when on, every tip the camera thread
    // tracks during an insertion restarts the model tip, as an operator click does, and a
    // tip that has left the plan triggers the adaptive replanning (core/planning/
    // replan_trigger.h). When off, the tracked tip is only shown.
    bool automaticTracking() const { return automatic_tracking_; }
    // Camera watchdog (procedure_tracking.cpp): with automatic tracking on, frames that stop
    // arriving for kCameraStallMs pause the insertion: the plan would otherwise be followed
    // blind while the operator believes the camera watches it.
    static constexpr qint64 kCameraStallMs = 1000;
    int trackedFrames() const { return tracked_frames_; }
    // What the insertion model predicts now, for the tracker's prior.
    TrackingPrior trackingPrior() const;

    // The planner watchdog: a planner busy this long past twice its time limit is reported.
    static constexpr qint64 kPlannerGraceMs = 1000;
    // Empty when the scenario can be planned; else why not (the strict loader's words).
    static QString scenarioProblem(const Scenario& scenario);
    // The camera calibration in force (none without a camera): recorded with the session.
    void setCameraCalibration(const std::optional<vision::CameraCalibration>& calibration) {
        calibration_ = calibration;
    }
    // What a camera that stops sending frames does to the insertion (camera.stall_policy).
    void setCameraStallPolicy(CameraStallPolicy policy) { stall_policy_ = policy; }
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
    // A frame from the camera thread: recorded during an insertion; its tracked tip feeds
    // the procedure when automatic tracking is on.
    void onCameraFrame(const needlesteer::console::ProcessedFrame& frame);
    // Drains the rig's telemetry; the console's frame timer calls it 30 times a second.
    void tick();
    // A click, tool edit or log line of the console (its t_s is ignored): into the session
    // of the insertion being recorded, at the session's time, or else kept in the journal
    // for the next insertion's session.
    void noteOperatorEvent(needlesteer::SessionEvent event);

  signals:
    void phaseChanged(needlesteer::console::RunPhase phase, const QString& detail);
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
    void onPlanned(const PlanOutcome& outcome);
    void acceptAdaptivePlan(const PlanOutcome& outcome);
    // From the tip `from` seen at insertion depth `depth_mm` (negative: the depth now).
    // Tracking: one more heading for the curvature fit; true when the ratio in force changed.
    bool learnCurvature(double heading_rad);
    void requestAdaptiveReplan(const Configuration& from, const QString& why,
                               double depth_mm = -1.0);
    void setPhase(const QString& detail);
    // Stops, latches, says what happened and what to do; `code` names it in the session.
    void raiseFault(const QString& what, const QString& todo, const char* code = "rig_fault");
    static constexpr double kTipToleranceMm = 0.1;  // the model tip's rounding, not a margin
    void beginRecording();
    void checkStalePlan();
    void endRecording(const std::string& reason);
    double sessionTime() const;
    Scenario planningScenario() const;  // the document without the simulation truth
    double estimatedDepth() const;
    Plan planInForce() const;
    void log(LogLevel level, const QString& text) { emit logMessage(level, text); }

    widgets::ScenarioDocument* document_;
    std::unique_ptr<PlannerThread> planner_;
    RigFactory rig_factory_;
    std::unique_ptr<RigSession> rig_;
    std::unique_ptr<InsertionRecording> recording_;
    OperatorJournal journal_;  // clicks, edits and log lines between insertions
    std::optional<vision::CameraCalibration> calibration_;
    CameraStallPolicy stall_policy_ = CameraStallPolicy::Pause;
    std::filesystem::path session_folder_ = InsertionRecording::defaultFolder();
    RunState state_;
    std::optional<PlanOutcome> current_plan_;
    std::vector<PlanOutcome> earlier_plans_;
    std::uint64_t initial_request_ = 0;
    TelemetryDigest digest_;
    std::vector<TelemetrySample> batch_;
    std::optional<Configuration> measured_tip_;
    // The heading of each tip correction, fused with the path since the last known point
    // (core/needle/click_heading_fusion.h); one per insertion, fed from the telemetry.
    std::optional<ClickHeadingFusion> click_fusion_;
    // With automatic tracking: how much the needle curves against the identified kappa_max
    // (core/needle/curvature_ratio_estimator.h); the plans use the fitted ratio once found.
    CurvatureRatioEstimator curvature_fit_;
    double commanded_depth_mm_ = 0.0;  // where the commanded turn was last accumulated
    int replans_ = 0;
    int tip_updates_ = 0;
    bool fault_latched_ = false;
    bool stale_plan_ = false;  // the last replan found no path: the plan in force is older
    double next_stale_check_mm_ = 0.0;
    static constexpr double kStaleLookaheadMm = 8.0;
    bool automatic_tracking_ = false;
    void checkCameraStall();
    void checkRigLink();           // procedure_safety.cpp
    void checkPlanner();           // procedure_safety.cpp
    void checkTipPosition();       // procedure_safety.cpp
    int near_obstacle_ = -1;       // the obstacle whose safety margin the tip is in (warned once)
    bool planner_warned_ = false;  // for the current busy spell
    QElapsedTimer since_last_frame_;
    bool frames_this_insertion_ = false;
    ReplanTrigger trigger_;
    int tracked_frames_ = 0;
    QString track_state_;
};

}  // namespace needlesteer::console

Q_DECLARE_METATYPE(needlesteer::console::RunPhase)
