#include "app/console/procedure_controller.h"

#include <cmath>
#include <type_traits>

namespace needlesteer::console {

namespace {

NoticeBanner::Severity toSeverity(NoticeSeverity s) {
    switch (s) {
        case NoticeSeverity::Info:
            return NoticeBanner::Severity::Info;
        case NoticeSeverity::Warning:
            return NoticeBanner::Severity::Warning;
        case NoticeSeverity::Fault:
            return NoticeBanner::Severity::Fault;
    }
    return NoticeBanner::Severity::Warning;
}

LogLevel toLogLevel(needlesteer::LogLevel level) {
    switch (level) {
        case needlesteer::LogLevel::Info:
            return LogLevel::Info;
        case needlesteer::LogLevel::Warning:
            return LogLevel::Warning;
        case needlesteer::LogLevel::Error:
            return LogLevel::Error;
    }
    return LogLevel::Warning;
}

ScenarioPart toPart(widgets::ScenarioPart part) {
    switch (part) {
        case widgets::ScenarioPart::Workspace:
            return ScenarioPart::Workspace;
        case widgets::ScenarioPart::Obstacles:
            return ScenarioPart::Obstacles;
        case widgets::ScenarioPart::Entry:
            return ScenarioPart::Entry;
        case widgets::ScenarioPart::Target:
            return ScenarioPart::Target;
        case widgets::ScenarioPart::Margin:
            return ScenarioPart::Margin;
        case widgets::ScenarioPart::Needle:
            return ScenarioPart::Needle;
        case widgets::ScenarioPart::Whole:
            return ScenarioPart::Whole;
    }
    return ScenarioPart::Whole;
}

FrameObservation observation(const ProcessedFrame& frame) {
    FrameObservation f;
    f.tracked = frame.tracked;
    f.tip_found = frame.tip_found;
    f.tip = frame.tip;
    f.depth_mm = frame.tracked ? frame.depth_mm : -1.0;
    f.track_state = frame.track_state.toStdString();
    f.reason = frame.reason.toStdString();
    return f;
}

}  // namespace

ProcedureController::ProcedureController(widgets::ScenarioDocument* document,
                                         std::unique_ptr<PlanningBackend> planner,
                                         RigFactory rig_factory, QObject* parent,
                                         ProcedurePolicy policy)
    : ProcedureController(document, std::make_unique<PlannerThread>(std::move(planner)), nullptr,
                          std::move(rig_factory), Clock{}, parent, policy) {}

ProcedureController::ProcedureController(widgets::ScenarioDocument* document, PlannerPort& planner,
                                         RigFactory rig_factory, Clock clock, QObject* parent,
                                         ProcedurePolicy policy)
    : ProcedureController(document, nullptr, &planner, std::move(rig_factory), std::move(clock),
                          parent, policy) {}

ProcedureController::ProcedureController(widgets::ScenarioDocument* document,
                                         std::unique_ptr<PlannerThread> owned, PlannerPort* port,
                                         RigFactory rig_factory, Clock clock, QObject* parent,
                                         ProcedurePolicy policy)
    : QObject(parent),
      document_(document),
      rig_factory_(std::move(rig_factory)),
      planner_thread_(std::move(owned)),
      clock_(std::move(clock)) {
    qRegisterMetaType<RunPhase>("needlesteer::RunPhase");
    PlannerPort& planner = planner_thread_ ? *planner_thread_ : *port;
    ProcedureRunner::RigFactory factory;
    if (rig_factory_) {
        // The rig is built from the document's scenario with its simulated truth (the
        // simulated rig's tissue); the procedure itself never sees the truth.
        factory = [this](std::string& error) { return rig_factory_(document_->scenario(), error); };
    }
    runner_ = std::make_unique<ProcedureRunner>(policy, planner, std::move(factory));
    wall_.start();
    if (!clock_) {
        clock_ = [this] { return static_cast<double>(wall_.nsecsElapsed()) * 1e-9; };
    }
    if (planner_thread_) {
        connect(planner_thread_.get(), &PlannerThread::answered, this, [this] { stepNow(); });
    }
    connect(document_, &widgets::ScenarioDocument::changed, this,
            &ProcedureController::onScenarioChanged);
    timer_.setInterval(static_cast<int>(std::lround(policy.step_period_s * 1000.0)));
    connect(&timer_, &QTimer::timeout, this, &ProcedureController::tick);
    timer_.start();
    stepNow({}, ScenarioEdit{document_->scenario(), ScenarioPart::Whole});
}

ProcedureController::~ProcedureController() {
    timer_.stop();
    runner_.reset();  // holds the motion of a rig still in use, before the planner goes
}

void ProcedureController::setTimerEnabled(bool on) {
    if (on) {
        timer_.start();
    } else {
        timer_.stop();
    }
}

void ProcedureController::stepNow(std::vector<OperatorCommand> commands,
                                  std::optional<ScenarioEdit> edit,
                                  std::vector<FrameObservation> frames) {
    ProcedureRunner::Step step =
        runner_->step(clock_(), std::move(commands), std::move(edit), std::move(frames));
    if (!step.telemetry.empty()) {
        for (const TelemetrySample& s : step.telemetry) {
            digest_.add(s);
        }
        if (recording_) {
            recording_->telemetry(step.telemetry);
        }
        emit telemetryBatch(step.telemetry);
    }
    for (const SupervisorAction& a : step.actions) {
        apply(a);
    }
}

void ProcedureController::apply(const SupervisorAction& a) {
    std::visit(
        [this](const auto& x) {
            using T = std::decay_t<decltype(x)>;
            if constexpr (std::is_same_v<T, action::BeginSession>) {
                digest_.reset();
                beginRecording();
            } else if constexpr (std::is_same_v<T, action::RecordEvent>) {
                if (recording_) {
                    recording_->event(x.event);
                }
            } else if constexpr (std::is_same_v<T, action::RecordPlan>) {
                if (recording_) {
                    recording_->plan(x.t_s, x.plan, x.is_replan, x.reason);
                }
            } else if constexpr (std::is_same_v<T, action::EndSession>) {
                endRecording(x.reason, x.final_error_mm);
            } else if constexpr (std::is_same_v<T, action::Notify>) {
                emit notice(toSeverity(x.severity), QString::fromStdString(x.key),
                            QString::fromStdString(x.what), QString::fromStdString(x.todo));
            } else if constexpr (std::is_same_v<T, action::ClearNotice>) {
                emit noticeCleared(QString::fromStdString(x.key));
            } else if constexpr (std::is_same_v<T, action::Log>) {
                log(toLogLevel(x.level), QString::fromStdString(x.text));
            } else if constexpr (std::is_same_v<T, action::PhaseChanged>) {
                if (x.phase == RunPhase::Editing) {
                    digest_.reset();
                }
                emit phaseChanged(x.phase, QString::fromStdString(x.detail));
            } else if constexpr (std::is_same_v<T, action::PlanChanged>) {
                onPlanChanged();
            } else if constexpr (std::is_same_v<T, action::TipApplied>) {
                emit tipCorrectionApplied(x.t_s, x.tip);
            } else if constexpr (std::is_same_v<T, action::TrackedTip>) {
                emit trackedTip(x.tip, QString::fromStdString(x.state));
            } else if constexpr (std::is_same_v<T, action::TrackingChanged>) {
                emit automaticTrackingChanged(x.on);
            }
            // The rig's and the planner's actions were carried out by the runner.
        },
        a);
}

// The earlier plans the window draws faintly: every plan an adaptive replan replaced, back to
// the initial plan of the insertion.
void ProcedureController::onPlanChanged() {
    const std::optional<PlanOutcome>& now = supervisor().currentPlan();
    if (!now) {
        earlier_plans_.clear();
    } else if (now->kind == PlanRequest::Kind::Initial) {
        earlier_plans_.clear();
    } else if (shown_plan_) {
        earlier_plans_.push_back(*shown_plan_);
        if (static_cast<int>(earlier_plans_.size()) > kEarlierPlansKept) {
            earlier_plans_.erase(earlier_plans_.begin());
        }
    }
    shown_plan_ = now;
    emit planChanged();
}

TrackingPrior ProcedureController::trackingPrior() const {
    TrackingPrior prior;
    const auto& latest = supervisor().latestSample();
    prior.inserting = insertionUnderway() && latest.has_value();
    if (latest) {
        prior.depth_mm = latest->insertion_depth_mm;
        prior.curvature_per_mm = supervisor().predictedCurvaturePerMm();
    }
    return prior;
}

void ProcedureController::plan() {
    command(OperatorCommand::Kind::Plan);
}

void ProcedureController::start() {
    command(OperatorCommand::Kind::Start);
}

void ProcedureController::pause() {
    command(OperatorCommand::Kind::Pause);
}

void ProcedureController::resume() {
    command(OperatorCommand::Kind::Resume);
}

void ProcedureController::stop() {
    command(OperatorCommand::Kind::Stop);
}

void ProcedureController::reset() {
    command(OperatorCommand::Kind::Reset);
}

void ProcedureController::correctTip(const Configuration& tip) {
    stepNow({OperatorCommand::correctTip(tip)});
}

void ProcedureController::setAutomaticTracking(bool on) {
    stepNow({OperatorCommand::automaticTracking(on)});
}

void ProcedureController::onScenarioChanged(widgets::ScenarioPart part) {
    stepNow({}, ScenarioEdit{document_->scenario(), toPart(part)});
}

void ProcedureController::onCameraFrame(const ProcessedFrame& frame) {
    if (recording_ && insertionUnderway() && !frame.rectified.empty()) {
        recording_->frame(frame.rectified, supervisor().sessionTime(), frame.index);
    }
    stepNow({}, std::nullopt, {observation(frame)});
}

void ProcedureController::tick() {
    stepNow();
}

}  // namespace needlesteer::console
