#include "sim/simulation_session.h"

#include <stdexcept>

#include "core/session/event_payloads.h"
#include "core/session/session_error.h"
#include "hw/recording/insertion_recording.h"
#include "sim/simulation_recording.h"

namespace needlesteer::sim {

SimulationSession::SimulationSession(const std::filesystem::path& file, const Scenario& scenario,
                                     const std::string& feedback, std::uint64_t seed,
                                     double control_rate_hz, double pixels_per_mm, bool live) {
    if (!live) {
        direct_ = std::make_unique<SimulationRecording>(file, scenario, feedback, seed,
                                                        control_rate_hz, pixels_per_mm);
        return;
    }
    if (std::filesystem::exists(file)) {
        throw SessionError(file.string() + ": already exists; a session is never overwritten");
    }
    std::string error;
    live_ = InsertionRecording::begin(file.parent_path(), scenario, std::nullopt, control_rate_hz,
                                      error, "simulate", file);
    if (!live_) {
        throw SessionError(error);
    }
}

SimulationSession::~SimulationSession() = default;

void SimulationSession::telemetry(const std::vector<TelemetrySample>& batch) {
    if (direct_) {
        for (const TelemetrySample& s : batch) {
            direct_->telemetry(s);
        }
    } else {
        live_->telemetry(batch);
    }
}

void SimulationSession::event(const SessionEvent& e) {
    if (direct_) {
        direct_->event(e);
    } else {
        live_->event(e);
    }
}

void SimulationSession::plan(double t_s, const PlanOutcome& plan, bool is_replan,
                             const std::string& reason) {
    if (!direct_) {
        live_->plan(t_s, plan, is_replan, reason);
        return;
    }
    RecordedPlan recorded;
    recorded.plan_id = plan.request_id;
    for (const Arc& a : plan.path) {
        recorded.arcs.push_back({a.start, a.kappa, a.length});
    }
    recorded.schedule = plan.schedule;
    recorded.reason = reason;
    recorded.planning_time_ms = plan.planning_time_ms;
    direct_->event(planEvent(t_s, recorded, is_replan));
}

void SimulationSession::frame(const cv::Mat& image, double t_s, std::int64_t frame_index) {
    if (direct_) {
        direct_->frame(image, t_s, frame_index);
    } else {
        live_->frame(image.clone(), t_s, frame_index);  // the recorder thread encodes it later
    }
}

void SimulationSession::finish(const std::string& end_reason, double final_error_mm) {
    if (direct_) {
        direct_->finish(end_reason, final_error_mm);
    } else {
        live_->finish(end_reason, final_error_mm);
    }
}

}  // namespace needlesteer::sim
