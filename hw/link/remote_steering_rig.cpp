#include "hw/link/remote_steering_rig.h"

#include "core/control/faults.h"

namespace needlesteer::link {

RemoteSteeringRig::RemoteSteeringRig(std::shared_ptr<RemoteRig> rig, std::string address)
    : rig_(std::move(rig)), address_(std::move(address)) {
    (void)rig_->takeReplies();  // what an earlier insertion left unread
}

std::string RemoteSteeringRig::description() const {
    const nlohmann::json info = rig_->controllerInfo();
    std::string text = "remote controller at " + address_;
    if (info.is_object() && info.contains("controller") && info["controller"].is_string()) {
        text += " (" + info["controller"].get<std::string>() + ")";
    }
    return text;
}

double RemoteSteeringRig::telemetryRateHz() const {
    // The console sees the controller's telemetry decimated to the link's rate.
    const nlohmann::json info = rig_->controllerInfo();
    if (info.is_object() && info.contains("telemetry_hz") && info["telemetry_hz"].is_number()) {
        return info["telemetry_hz"].get<double>();
    }
    return 100.0;
}

ControllerLimits RemoteSteeringRig::limits() const {
    ControllerLimits limits;
    const nlohmann::json info = rig_->controllerInfo();
    if (info.is_object() && info.contains("limits") && info["limits"].is_object()) {
        const nlohmann::json& l = info["limits"];
        if (l.contains("max_depth_mm") && l["max_depth_mm"].is_number()) {
            limits.max_depth_mm = l["max_depth_mm"].get<double>();
        }
    }
    return limits;
}

bool RemoteSteeringRig::connected(std::string& reason) const {
    if (rig_->linkState() == LinkState::Connected) {
        return true;
    }
    const std::string last = rig_->lastError();
    reason = "not connected to the controller at " + address_ +
             (last.empty() ? std::string() : " (" + last + ")") +
             ". Start needlesteer-controller there (docs/controller-protocol.md) or fix "
             "robot.controller_address; the console reconnects by itself";
    return false;
}

bool RemoteSteeringRig::loadSchedule(const DutyCycleSchedule& schedule, std::string& reason) {
    if (!connected(reason)) {
        return false;
    }
    schedule_id_ = rig_->sendSchedule(schedule);
    return true;
}

bool RemoteSteeringRig::startInsertion(std::string& reason) {
    if (!connected(reason)) {
        return false;
    }
    refusal_.reset();
    motion_id_ = rig_->send(CommandName::Start);
    return true;
}

bool RemoteSteeringRig::resumeInsertion(std::string& reason) {
    if (!connected(reason)) {
        return false;
    }
    motion_id_ = rig_->send(CommandName::Resume);
    return true;
}

bool RemoteSteeringRig::correctTip(const TipCorrection& correction, std::string& reason) {
    if (!connected(reason)) {
        return false;
    }
    rig_->send(CommandName::CorrectTip, tipCorrectionToJson(correction));
    return true;
}

bool RemoteSteeringRig::reset(std::string& reason) {
    if (!connected(reason)) {
        return false;
    }
    refusal_.reset();
    rig_->send(CommandName::Reset);
    return true;
}

RigStatus RemoteSteeringRig::status() const {
    RigStatus s;
    s.insertion_done = rig_->insertionComplete();
    if (const auto status = rig_->status()) {
        s.fault_flags = status->fault_flags;
        if (status->fault_flags != 0) {
            s.fault = status->fault.empty()
                          ? "the controller reports a fault: " + faultNames(status->fault_flags)
                          : "the controller reports: " + status->fault;
        }
    }
    if (refusal_ && s.fault.empty()) {
        s.fault = *refusal_;
    }
    s.refused = refusal_.has_value();
    switch (rig_->linkState()) {
        case LinkState::Connected:
            break;
        case LinkState::Silent:
            s.link_problem = "nothing heard from the controller at " + address_ + " for " +
                             std::to_string(static_cast<int>(kLinkTimeoutS * 1000)) + " ms";
            break;
        case LinkState::Disconnected: {
            const std::string last = rig_->lastError();
            s.link_problem = "the link to the controller at " + address_ + " is lost" +
                             (last.empty() ? std::string() : ": " + last);
            break;
        }
    }
    return s;
}

std::vector<std::string> RemoteSteeringRig::takeNotices() {
    std::vector<std::string> out;
    for (const CommandReply& r : rig_->takeReplies()) {
        if (r.ok) {
            continue;
        }
        const std::string text = "the controller refused " + r.name + ": " + r.reason;
        out.push_back(text);
        if (r.id == schedule_id_ || r.id == motion_id_) {
            refusal_ = text;  // the insertion cannot go on as the procedure believes
        }
    }
    for (std::string& refusal : rig_->takeRefusals()) {
        out.push_back("the controller refused a message: " + refusal);
    }
    return out;
}

}  // namespace needlesteer::link
