#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "app/controller/controller_backend.h"
#include "app/controller/event_log.h"
#include "core/scenario/scenario.h"

namespace needlesteer {
class Recorder;
}

// Every insertion the controller process runs is recorded without being asked,
// as the console records its own: a decorator over the robot backend that opens a session
// at each start and writes what passes through it - every telemetry sample the link thread
// drains, each schedule the console loads (as a replan with its duty-cycle schedule; the
// controller never sees the arcs), start, hold, resume, tip corrections, the end and the
// link's own event lines. Faults are the recorder's: every change of the telemetry's fault
// flags becomes a fault event. A session ends at the schedule's end, on reset, or when the
// process exits; after SIGKILL it is readable up to its last batch, marked interrupted.
//
// Everything here runs on the link thread, which drains the telemetry and is the recorder's
// one telemetry producer; finishing a session (draining it to disk) happens on a closer
// thread so the link keeps serving heartbeats meanwhile.
namespace needlesteer::controller {

struct RecordingSettings {
    std::filesystem::path folder;      // where sessions go; created when missing
    std::optional<Scenario> scenario;  // the rig's scenario, recorded with each session
    double control_rate_hz = 1000.0;
};

class RecordingBackend : public ControllerBackend {
  public:
    RecordingBackend(std::unique_ptr<ControllerBackend> inner, RecordingSettings settings,
                     EventLog& log);
    ~RecordingBackend() override;

    // The folder sessions go to by default: $NEEDLESTEER_SESSION_DIR when set, else
    // $XDG_DATA_HOME/needlesteer/sessions, else ~/.local/share/needlesteer/sessions (where
    // the console writes its own).
    static std::filesystem::path defaultFolder();

    // A line of the link's event log, recorded while a session is open.
    void note(const std::string& line);

    ControllerLimits limits() const override { return inner_->limits(); }
    bool loadSchedule(const DutyCycleSchedule& schedule, std::string& reason) override;
    bool startInsertion(std::string& reason) override;
    void holdMotion() override;
    bool resumeInsertion(std::string& reason) override;
    bool correctTip(const TipCorrection& correction, std::string& reason) override;
    bool reset(std::string& reason) override;
    RigStatus status() const override { return inner_->status(); }
    std::size_t drainTelemetry(std::vector<TelemetrySample>& out) override;
    std::optional<Eigen::Matrix4d> endEffectorPose() const override {
        return inner_->endEffectorPose();
    }
    void shutdown() override;
    std::string description() const override { return inner_->description(); }
    double telemetryRateHz() const override { return inner_->telemetryRateHz(); }

  private:
    void begin();
    void finish(const std::string& reason);

    std::unique_ptr<ControllerBackend> inner_;
    RecordingSettings settings_;
    EventLog& log_;
    std::unique_ptr<Recorder> recorder_;
    std::filesystem::path file_;
    std::optional<DutyCycleSchedule> schedule_;  // the last one loaded
    std::uint64_t schedules_ = 0;
    double t_s_ = 0.0;  // the control clock of the latest sample: the session clock
    std::thread closer_;
};

}  // namespace needlesteer::controller
