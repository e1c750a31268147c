#include "app/controller/recording_backend.h"

#include <cstdlib>

#include "core/scenario/scenario_writer.h"
#include "core/session/event_payloads.h"
#include "core/session/session_error.h"
#include "core/session/session_files.h"
#include "hw/recording/recorder.h"

namespace needlesteer::controller {

namespace {

// A schedule the console loaded, as a recorded plan: the controller has no arcs.
SessionEvent scheduleEvent(double t_s, const DutyCycleSchedule& schedule, std::uint64_t id,
                           bool is_replan) {
    RecordedPlan plan;
    plan.plan_id = id;
    plan.schedule = schedule;
    plan.reason = is_replan ? "schedule from the console" : "initial schedule from the console";
    return planEvent(t_s, plan, is_replan);
}

}  // namespace

std::filesystem::path RecordingBackend::defaultFolder() {
    return defaultSessionFolder();
}

RecordingBackend::RecordingBackend(std::unique_ptr<ControllerBackend> inner,
                                   RecordingSettings settings, EventLog& log)
    : inner_(std::move(inner)), settings_(std::move(settings)), log_(log) {}

RecordingBackend::~RecordingBackend() {
    shutdown();
    if (closer_.joinable()) {
        closer_.join();
    }
}

void RecordingBackend::begin() {
    if (recorder_) {
        return;
    }
    std::error_code ec;
    std::filesystem::create_directories(settings_.folder, ec);
    SessionSetup setup;
    setup.source = "controller";
    setup.control_rate_hz = settings_.control_rate_hz;
    if (settings_.scenario) {
        setup.scenario_name = settings_.scenario->name;
        setup.scenario_json = writeScenario(*settings_.scenario);
    }
    try {
        file_ = newSessionPath(settings_.folder,
                               setup.scenario_name.empty() ? "controller" : setup.scenario_name);
        recorder_ = std::make_unique<Recorder>(file_, setup);
    } catch (const SessionError& e) {
        log_.write(std::string("this insertion is NOT recorded: ") + e.what());
        return;
    }
    log_.write("recording the session to " + file_.string());
    recorder_->pushEvent(runEvent(t_s_, EventKind::Start, "console"));
    if (schedule_) {
        recorder_->pushEvent(scheduleEvent(t_s_, *schedule_, schedules_, false));
    }
}

void RecordingBackend::finish(const std::string& reason) {
    if (!recorder_) {
        return;
    }
    recorder_->pushEvent(runEvent(t_s_, EventKind::Stop, reason));
    recorder_->setOutcome(SessionOutcome{reason, std::nullopt});
    if (closer_.joinable()) {
        closer_.join();
    }
    // Draining and closing the database waits on the disk: not on the link thread.
    closer_ = std::thread([recorder = std::shared_ptr<Recorder>(std::move(recorder_)), file = file_,
                           &log = log_] {
        recorder->stop();
        const RecorderStats stats = recorder->stats();
        if (stats.failed) {
            log.write("the session recording failed: " + stats.error);
        } else {
            log.write("session saved: " + file.string() + " (" +
                      std::to_string(stats.telemetry_written) + " samples, " +
                      std::to_string(stats.telemetry_dropped + stats.events_dropped) + " dropped)");
        }
    });
}

void RecordingBackend::note(const std::string& line) {
    if (recorder_) {
        recorder_->pushEvent(logEvent(t_s_, "info", line));
    }
}

bool RecordingBackend::loadSchedule(const DutyCycleSchedule& schedule, std::string& reason) {
    if (!inner_->loadSchedule(schedule, reason)) {
        return false;
    }
    schedule_ = schedule;
    ++schedules_;
    if (recorder_) {
        recorder_->pushEvent(scheduleEvent(t_s_, schedule, schedules_, true));
    }
    return true;
}

bool RecordingBackend::startInsertion(std::string& reason) {
    if (!inner_->startInsertion(reason)) {
        return false;
    }
    begin();
    return true;
}

void RecordingBackend::holdMotion() {
    inner_->holdMotion();
    if (recorder_) {
        recorder_->pushEvent(runEvent(t_s_, EventKind::Pause, "hold"));
    }
}

bool RecordingBackend::resumeInsertion(std::string& reason) {
    if (!inner_->resumeInsertion(reason)) {
        return false;
    }
    if (recorder_) {
        recorder_->pushEvent(runEvent(t_s_, EventKind::Resume, "console"));
    }
    return true;
}

bool RecordingBackend::correctTip(const TipCorrection& c, std::string& reason) {
    if (!inner_->correctTip(c, reason)) {
        return false;
    }
    if (recorder_) {
        Configuration tip;
        tip.position = {c.x_mm, c.y_mm};
        tip.angle_rad = c.angle_rad;
        recorder_->pushEvent(tipUpdateEvent(t_s_, tip, "console"));
    }
    return true;
}

bool RecordingBackend::reset(std::string& reason) {
    finish("reset");
    schedule_.reset();
    return inner_->reset(reason);
}

std::size_t RecordingBackend::drainTelemetry(std::vector<TelemetrySample>& out) {
    const std::size_t first = out.size();
    const std::size_t n = inner_->drainTelemetry(out);
    for (std::size_t i = first; i < out.size(); ++i) {
        t_s_ = out[i].t_s;
        if (recorder_) {
            recorder_->pushTelemetry(out[i]);  // a full channel counts a drop; never waits
        }
    }
    if (recorder_ && inner_->status().insertion_done) {
        finish("plan_complete");
    }
    return n;
}

void RecordingBackend::shutdown() {
    finish("controller exit");
    inner_->shutdown();
}

}  // namespace needlesteer::controller
