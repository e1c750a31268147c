#include "app/console/procedure_controller.h"

#include <cmath>

#include "core/common/angles.h"
#include "core/needle/unicycle_model.h"
#include "core/scenario/scenario_error.h"
#include "core/scenario/scenario_loader.h"
#include "core/scenario/scenario_writer.h"
#include "core/session/event_payloads.h"

namespace needlesteer::console {

using Severity = NoticeBanner::Severity;

namespace {

QString planSummary(const PlanOutcome& p) {
    return QObject::tr("%1 arc(s), %2 mm, planned in %3 ms")
        .arg(p.path.size())
        .arg(p.path_length_mm, 0, 'f', 1)
        .arg(p.planning_time_ms, 0, 'f', 1);
}

}  // namespace

ProcedureController::ProcedureController(widgets::ScenarioDocument* document,
                                         std::unique_ptr<PlanningBackend> planner,
                                         RigFactory rig_factory, QObject* parent)
    : QObject(parent), document_(document), rig_factory_(std::move(rig_factory)) {
    qRegisterMetaType<RunPhase>("needlesteer::console::RunPhase");
    if (planner) {
        planner_ = std::make_unique<PlannerThread>(std::move(planner));
        connect(planner_.get(), &PlannerThread::planned, this, &ProcedureController::onPlanned);
    }
    connect(document_, &widgets::ScenarioDocument::changed, this,
            &ProcedureController::onScenarioChanged);
    batch_.reserve(4096);
}

ProcedureController::~ProcedureController() {
    if (rig_) {
        rig_->stop();
    }
}

bool ProcedureController::can(RunAction action) const {
    if (action == RunAction::Plan && planner_ == nullptr) {
        return false;
    }
    if (action == RunAction::Start && !rig_factory_) {
        return false;
    }
    return state_.can(action);
}

QString ProcedureController::scenarioProblem(const Scenario& scenario) {
    // The strict loader is the one definition of a valid scenario: what it would refuse in a
    // file, the console refuses to plan (entry outside the workspace, target in an obstacle).
    try {
        parseScenario(writeScenario(scenario), "scenario");
    } catch (const ScenarioError& e) {
        return QString::fromStdString(e.keyPath() + ": " + e.detail());
    } catch (const std::exception& e) {
        return QString::fromStdString(e.what());
    }
    return {};
}

Scenario ProcedureController::planningScenario() const {
    Scenario s = document_->scenario();
    s.simulation.reset();  // the planner never sees the simulated truth
    // The natural curvature tracking has measured, for the planner and the DC mapping (2).
    s.needle.kappa_max_per_mm *= curvature_fit_.ratioInForce();
    return s;
}

Configuration ProcedureController::estimatedTip() const {
    if (const auto& last = digest_.latest()) {
        return Configuration{{last->model_tip_x_mm, last->model_tip_y_mm},
                             last->model_tip_angle_rad};
    }
    return document_->scenario().entry;
}

std::optional<double> ProcedureController::distanceToTarget() const {
    if (!state_.insertionUnderway()) {
        return std::nullopt;
    }
    const Configuration tip = estimatedTip();
    return (tip.position - document_->scenario().target.position).norm();
}

void ProcedureController::setPhase(const QString& detail) {
    emit phaseChanged(state_.phase(), detail);
}

void ProcedureController::plan() {
    if (planner_ == nullptr) {
        emit notice(Severity::Fault, QStringLiteral("no-planner"), tr("No planner is available."),
                    tr("This build has no planning backend; see the log."));
        return;
    }
    if (const QString problem = scenarioProblem(document_->scenario()); !problem.isEmpty()) {
        emit notice(Severity::Warning, QStringLiteral("scenario-invalid"),
                    tr("The scenario cannot be planned: %1.").arg(problem),
                    tr("Fix it with the tools (or undo), then press Plan again."));
        log(LogLevel::Warning, tr("Plan refused: %1").arg(problem));
        return;
    }
    if (!state_.requestPlan()) {
        return;
    }
    emit noticeCleared(QStringLiteral("scenario-invalid"));
    PlanRequest request;
    request.kind = PlanRequest::Kind::Initial;
    request.scenario = planningScenario();
    request.tip = request.scenario.entry;
    initial_request_ = planner_->request(std::move(request));
    log(LogLevel::Info, tr("Planning from the entry point (request %1)…").arg(initial_request_));
    setPhase(tr("The Arc-based RRT is searching for a path."));
}

void ProcedureController::onPlanned(const PlanOutcome& outcome) {
    if (outcome.kind == PlanRequest::Kind::Adaptive) {
        acceptAdaptivePlan(outcome);
        return;
    }
    if (state_.phase() != RunPhase::Planning || outcome.request_id != initial_request_) {
        return;
    }
    const bool valid = outcome.success && outcome.reaches_target;
    state_.planFinished(valid);
    if (!valid) {
        current_plan_.reset();
        emit planChanged();
        const QString reason =
            QString::fromStdString(outcome.reason.empty() ? "no path found" : outcome.reason);
        log(LogLevel::Warning,
            tr("No plan: %1 (%2 ms)").arg(reason).arg(outcome.planning_time_ms, 0, 'f', 0));
        emit notice(Severity::Warning, QStringLiteral("plan-failed"),
                    tr("No path reaches the target: %1.").arg(reason),
                    tr("Move the target or the entry, shrink an obstacle or the safety margin, "
                       "then Plan again."));
        setPhase(tr("No plan. Change the scenario and press Plan."));
        return;
    }
    emit noticeCleared(QStringLiteral("plan-failed"));
    current_plan_ = outcome;
    earlier_plans_.clear();
    emit planChanged();
    log(LogLevel::Info, tr("Plan ready: %1.").arg(planSummary(outcome)));
    setPhase(tr("Plan ready: %1. Press Start to insert.").arg(planSummary(outcome)));
}

void ProcedureController::acceptAdaptivePlan(const PlanOutcome& outcome) {
    if (!state_.insertionUnderway() || state_.phase() == RunPhase::Done) {
        return;
    }
    if (!outcome.success || !outcome.reaches_target) {
        trigger_.replanned(estimatedDepth(), false);  // wait before the tracker asks again
    }
    if (!outcome.success) {
        log(LogLevel::Warning, tr("Replanning failed: %1; the last plan stays in force.")
                                   .arg(QString::fromStdString(outcome.reason)));
        emit notice(Severity::Warning, QStringLiteral("replan-failed"),
                    tr("Replanning found no valid path (%1); the last plan stays in force.")
                        .arg(QString::fromStdString(outcome.reason)),
                    tr("Correct the tip again, or press Stop if the needle is off course. The "
                       "console stops by itself before the needle would reach an obstacle."));
        stale_plan_ = true;
        next_stale_check_mm_ = 0.0;
        return;
    }
    stale_plan_ = false;
    if (current_plan_) {
        earlier_plans_.push_back(*current_plan_);
        if (static_cast<int>(earlier_plans_.size()) > kEarlierPlansKept) {
            earlier_plans_.erase(earlier_plans_.begin());
        }
    }
    current_plan_ = outcome;
    ++replans_;
    if (recording_) {
        recording_->plan(sessionTime(), outcome, true, outcome.adjusted ? "adjusted" : "replanned");
    }
    if (rig_) {
        rig_->updateSchedule(outcome.schedule);
    }
    emit planChanged();
    log(LogLevel::Info,
        tr("Replanned (%1): %2.")
            .arg(outcome.adjusted ? tr("arcs adjusted") : tr("new path"), planSummary(outcome)));
    if (!outcome.reaches_target) {
        emit notice(Severity::Warning, QStringLiteral("replan-misses"),
                    tr("The adapted plan no longer reaches the target."),
                    tr("Keep inserting to get as close as possible, or press Stop."));
    } else {
        emit noticeCleared(QStringLiteral("replan-misses"));
        emit noticeCleared(QStringLiteral("replan-failed"));
    }
}

void ProcedureController::start() {
    if (!can(RunAction::Start) || !current_plan_) {
        return;
    }
    std::string error;
    rig_ = rig_factory_(document_->scenario(), error);
    if (!rig_) {
        emit notice(Severity::Fault, QStringLiteral("rig-unavailable"),
                    tr("The rig could not be prepared: %1").arg(QString::fromStdString(error)),
                    tr("Check Settings > Rig configuration, then press Start again."));
        log(LogLevel::Error, tr("Rig not available: %1").arg(QString::fromStdString(error)));
        return;
    }
    if (!rig_->start(current_plan_->schedule, error)) {
        rig_.reset();
        emit notice(Severity::Fault, QStringLiteral("rig-start"),
                    tr("The insertion did not start: %1").arg(QString::fromStdString(error)),
                    tr("Fix the cause shown, then press Start again."));
        log(LogLevel::Error, tr("Start failed: %1").arg(QString::fromStdString(error)));
        return;
    }
    state_.start();
    stale_plan_ = false;
    trigger_.reset();
    tracked_frames_ = 0;
    track_state_.clear();
    frames_this_insertion_ = false;
    since_last_frame_.invalidate();
    beginRecording();
    digest_.reset();
    measured_tip_.reset();
    click_fusion_.emplace(document_->scenario().entry.position);
    curvature_fit_ = CurvatureRatioEstimator();
    commanded_depth_mm_ = 0.0;
    replans_ = 0;
    tip_updates_ = 0;
    fault_latched_ = false;
    near_obstacle_ = -1;
    log(LogLevel::Info,
        tr("Insertion started on %1.").arg(QString::fromStdString(rig_->description())));
    setPhase(
        tr("Inserting. Correct the tip with the Tip tool (K) when it drifts; Esc or Space stops."));
}

void ProcedureController::pause() {
    if (rig_ && state_.pause()) {
        rig_->pause();
        if (recording_) {
            recording_->event(runEvent(sessionTime(), EventKind::Pause, "operator"));
        }
        log(LogLevel::Info, tr("Paused at %1 mm.").arg(estimatedDepth(), 0, 'f', 1));
        setPhase(tr("Paused: the arm holds the needle. Resume continues the plan."));
    }
}

void ProcedureController::resume() {
    if (rig_ && state_.resume()) {
        rig_->resume();
        if (recording_) {
            recording_->event(runEvent(sessionTime(), EventKind::Resume, "operator"));
        }
        log(LogLevel::Info, tr("Resumed."));
        setPhase(tr("Inserting. Esc or Space stops."));
    }
}

void ProcedureController::stop() {
    if (rig_) {
        rig_->stop();  // first, whatever the state: Stop must never be refused
    }
    if (state_.stop()) {
        if (recording_) {
            recording_->event(runEvent(sessionTime(), EventKind::Stop, "operator stop"));
        }
        log(LogLevel::Warning,
            tr("STOP by the operator at %1 mm.").arg(estimatedDepth(), 0, 'f', 1));
        setPhase(
            tr("Stopped: no insertion, no spin; the arm holds its pose. Resume continues, "
               "Reset starts over."));
    }
}

void ProcedureController::reset() {
    if (!state_.reset()) {
        return;
    }
    if (planner_) {
        planner_->cancel();
    }
    if (rig_) {
        rig_->stop();
        rig_.reset();
    }
    endRecording("reset");
    stale_plan_ = false;
    trigger_.reset();
    current_plan_.reset();
    earlier_plans_.clear();
    digest_.reset();
    measured_tip_.reset();
    click_fusion_.reset();
    curvature_fit_ = CurvatureRatioEstimator();
    replans_ = 0;
    tip_updates_ = 0;
    fault_latched_ = false;
    emit planChanged();
    log(LogLevel::Info, tr("Reset: the scenario is kept; press Plan to start again."));
    setPhase(tr("Mark the workspace, obstacles, entry and target, then press Plan."));
}

double ProcedureController::estimatedDepth() const {
    return digest_.latest() ? digest_.latest()->insertion_depth_mm : 0.0;
}

void ProcedureController::correctTip(const Configuration& tip) {
    const bool moving = state_.phase() == RunPhase::Inserting ||
                        state_.phase() == RunPhase::Paused || state_.phase() == RunPhase::Stopped;
    if (!moving) {
        emit notice(Severity::Info, QStringLiteral("tip-not-inserting"),
                    tr("Tip corrections apply during an insertion only."),
                    tr("Plan and Start first; then click the tip and drag along the needle."));
        return;
    }
    // A dragged orientation is degrees off; the chord from the last known point (the entry,
    // then each correction) with the turn commanded since says more (section VI-B). The
    // position is the click's.
    const Configuration applied = click_fusion_ ? click_fusion_->fuse(tip) : tip;
    measured_tip_ = applied;
    ++tip_updates_;
    const double depth = estimatedDepth();
    const double t = digest_.latest() ? digest_.latest()->t_s : 0.0;
    if (rig_) {
        rig_->correctTip(applied, depth);
    }
    emit tipCorrectionApplied(t, applied);
    if (recording_) {
        recording_->event(tipUpdateEvent(t, applied, "operator"));
    }
    log(LogLevel::Info, tr("Tip correction %1 at depth %2 mm: (%3, %4) mm, %5° (dragged %6°, "
                           "fused with the path since the last known point).")
                            .arg(tip_updates_)
                            .arg(depth, 0, 'f', 1)
                            .arg(applied.position.x(), 0, 'f', 1)
                            .arg(applied.position.y(), 0, 'f', 1)
                            .arg(radToDeg(applied.angle_rad), 0, 'f', 1)
                            .arg(radToDeg(tip.angle_rad), 0, 'f', 1));
    requestAdaptiveReplan(applied, tr("tip correction"));
}

void ProcedureController::requestAdaptiveReplan(const Configuration& from, const QString& why,
                                                double depth_mm) {
    if (planner_ == nullptr || !current_plan_) {
        return;
    }
    PlanRequest request;
    request.kind = PlanRequest::Kind::Adaptive;
    request.scenario = planningScenario();
    request.tip = from;
    request.depth_mm = depth_mm >= 0.0 ? depth_mm : estimatedDepth();
    request.previous_path = current_plan_->path;
    request.previous_start_depth_mm = current_plan_->start_depth_mm;
    const std::uint64_t id = planner_->request(std::move(request));
    log(LogLevel::Info, tr("Adaptive replanning after %1 (request %2).").arg(why).arg(id));
}

void ProcedureController::onScenarioChanged(widgets::ScenarioPart part) {
    if (state_.phase() == RunPhase::Planned || state_.phase() == RunPhase::Planning) {
        if (state_.phase() == RunPhase::Planning && planner_) {
            planner_->cancel();
            state_.planFinished(false);
        } else {
            state_.scenarioEdited();
        }
        current_plan_.reset();
        emit planChanged();
        setPhase(tr("The scenario changed: press Plan for a new path."));
        return;
    }
    if (!state_.insertionUnderway() || state_.phase() == RunPhase::Done) {
        return;
    }
    if (part == widgets::ScenarioPart::Entry) {
        log(LogLevel::Warning, tr("The entry point changed during the insertion; the insertion "
                                  "keeps the entry it started from."));
        return;
    }
    if (recording_) {
        const Scenario& now = document_->scenario();
        recording_->event(part == widgets::ScenarioPart::Target
                              ? targetChangeEvent(sessionTime(), now.target)
                              : workspaceChangeEvent(sessionTime(), now.workspace, now.obstacles,
                                                     now.safety_margin_mm));
    }
    // The workspace changed under the needle (section IV-A): adapt from the best tip.
    // The model tip already starts from the last correction (RigSession::correctTip).
    requestAdaptiveReplan(estimatedTip(), tr("a workspace change"));
}

void ProcedureController::tick() {
    checkPlanner();  // before an insertion too: the initial plan
    if (!rig_) {
        return;
    }
    batch_.clear();
    rig_->drainTelemetry(batch_);
    std::uint32_t faults = 0;
    const double kappa_max = document_->scenario().needle.kappa_max_per_mm;
    for (const TelemetrySample& s : batch_) {
        digest_.add(s);
        faults |= s.fault_flags;
        // (2) with the identified kappa_max: the turn the duty cycle in force commands.
        const double increment = s.insertion_depth_mm - commanded_depth_mm_;
        const double commanded = effectiveCurvature(kappa_max, s.dc_reference, s.direction);
        commanded_depth_mm_ = s.insertion_depth_mm;
        curvature_fit_.addCommanded(increment, commanded);
        if (click_fusion_) {
            click_fusion_->addCommanded(increment, commanded);
        }
    }
    if (!batch_.empty()) {
        if (recording_) {
            recording_->telemetry(batch_);
        }
        emit telemetryBatch(batch_);
    }
    if (faults != 0 && !fault_latched_ && state_.insertionUnderway() &&
        state_.phase() != RunPhase::Done) {
        raiseFault(QString::fromStdString(rig_->faultDescription(faults)),
                   tr("The arm holds its pose. Read the log, fix the cause, then Reset."));
        return;
    }
    checkTipPosition();  // first: a tip inside an obstacle is a fault, not a stale plan
    checkStalePlan();
    checkCameraStall();
    checkRigLink();
    if (state_.phase() == RunPhase::Inserting && rig_->insertionComplete()) {
        state_.finished();
        const auto d = distanceToTarget();
        QString detail = tr("The plan was followed to its end");
        if (d) {
            detail += tr(": the model tip is %1 mm from the target").arg(*d, 0, 'f', 1);
        }
        if (const auto seen = rig_->observedTip()) {
            detail += tr("; on the image the tip is %1 mm from it")
                          .arg((seen->position - document_->scenario().target.position).norm(), 0,
                               'f', 1);
        }
        log(LogLevel::Info, detail + QStringLiteral("."));
        endRecording("plan_complete");
        setPhase(detail + tr(". Reset to start again."));
    }
}

}  // namespace needlesteer::console
