#pragma once

#include <memory>
#include <optional>
#include <string>

#include "core/control/steering_rig.h"
#include "hw/link/remote_rig.h"

// The rig on another computer (the paper's two-PC setup, section VI-A) as the insertion
// procedure drives it: a needlesteer-controller process reached over the OpenIGTLink link
// (remote_rig.h), which the console keeps connected across insertions. Every operation only
// queues its command on the link and returns; the controller's replies come back later, and
// a refused start or resume is reported by status() as the rig's fault, so nothing here
// waits on the network. The controller holds the needle by itself when the link goes
// silent; status().link_problem says so, and the procedure pauses too.
namespace needlesteer::link {

class RemoteSteeringRig : public SteeringRig {
  public:
    RemoteSteeringRig(std::shared_ptr<RemoteRig> rig, std::string address);

    std::string description() const override;
    double telemetryRateHz() const override;
    ControllerLimits limits() const override;
    bool loadSchedule(const DutyCycleSchedule& schedule, std::string& reason) override;
    bool startInsertion(std::string& reason) override;
    void holdMotion() override { rig_->stop(); }
    bool resumeInsertion(std::string& reason) override;
    bool correctTip(const TipCorrection& correction, std::string& reason) override;
    bool reset(std::string& reason) override;
    RigStatus status() const override;
    std::size_t drainTelemetry(std::vector<TelemetrySample>& out) override {
        return rig_->drainTelemetry(out);
    }
    std::vector<std::string> takeNotices() override;
    std::optional<Eigen::Matrix4d> endEffectorPose() const override {
        return rig_->endEffectorPose();
    }

  private:
    bool connected(std::string& reason) const;

    std::shared_ptr<RemoteRig> rig_;
    std::string address_;
    // The ids of the motion commands sent (set_schedule, start, resume) whose refusal stops
    // the insertion, and the refusal when one came.
    std::string schedule_id_, motion_id_;
    std::optional<std::string> refusal_;
};

}  // namespace needlesteer::link
