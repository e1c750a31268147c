#include "hw/recording/insertion_recording.h"

#include "core/scenario/scenario_writer.h"
#include "core/session/event_payloads.h"
#include "core/session/session_error.h"
#include "core/session/session_files.h"
#include "hw/recording/recorder.h"

namespace needlesteer {

std::filesystem::path InsertionRecording::defaultFolder() {
    return defaultSessionFolder();
}

std::unique_ptr<InsertionRecording> InsertionRecording::begin(
    const std::filesystem::path& folder, const Scenario& scenario,
    const std::optional<vision::CameraCalibration>& calibration, double control_rate_hz,
    std::string& error, const std::string& source, const std::filesystem::path& file) {
    std::error_code ec;
    std::filesystem::create_directories(folder, ec);
    if (ec) {
        error = "cannot create the sessions folder " + folder.string() + ": " + ec.message();
        return nullptr;
    }
    std::unique_ptr<InsertionRecording> r(new InsertionRecording);
    SessionSetup setup;
    setup.source = source;
    setup.scenario_name = scenario.name;
    setup.scenario_json = writeScenario(scenario);
    setup.control_rate_hz = control_rate_hz;
    if (calibration) {
        setup.calibration_json = vision::calibrationToJson(*calibration);
        setup.pixels_per_mm = calibration->px_per_mm;
    }
    try {
        r->file_ = file.empty() ? newSessionPath(folder, scenario.name) : file;
        r->recorder_ = std::make_unique<Recorder>(r->file_, setup);
    } catch (const SessionError& e) {
        error = e.what();
        return nullptr;
    }
    return r;
}

InsertionRecording::~InsertionRecording() {
    finish("console closed", std::nullopt);
}

void InsertionRecording::telemetry(const std::vector<TelemetrySample>& batch) {
    for (const TelemetrySample& s : batch) {
        recorder_->pushTelemetry(s);  // a full channel counts a drop; never waits
    }
}

void InsertionRecording::plan(double t_s, const PlanOutcome& plan, bool is_replan,
                              const std::string& reason) {
    RecordedPlan recorded;
    recorded.plan_id = plan.request_id;
    for (const Arc& a : plan.path) {
        recorded.arcs.push_back({a.start, a.kappa, a.length});
    }
    recorded.schedule = plan.schedule;
    recorded.reason = reason;
    recorded.planning_time_ms = plan.planning_time_ms;
    recorder_->pushEvent(planEvent(t_s, recorded, is_replan));
}

void InsertionRecording::event(const SessionEvent& event) {
    recorder_->pushEvent(event);
}

void InsertionRecording::frame(const cv::Mat& image, double t_s, std::int64_t frame_index) {
    recorder_->pushFrame(image, t_s, frame_index);
}

void InsertionRecording::finish(const std::string& end_reason,
                                std::optional<double> final_error_mm) {
    if (!recorder_ || finished_) {
        return;
    }
    finished_ = true;
    SessionOutcome outcome;
    outcome.end_reason = end_reason;
    outcome.final_error_mm = final_error_mm;
    recorder_->setOutcome(outcome);
    recorder_->stop();
}

std::uint64_t InsertionRecording::dropped() const {
    const RecorderStats s = recorder_->stats();
    return s.telemetry_dropped + s.events_dropped + s.frames_dropped;
}

std::string InsertionRecording::failure() const {
    const RecorderStats s = recorder_->stats();
    return s.failed ? s.error : std::string();
}

}  // namespace needlesteer
