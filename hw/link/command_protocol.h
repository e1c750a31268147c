#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/control/duty_cycle_schedule.h"
#include "core/control/steering_rig.h"

// The command protocol of the controller link: STRING messages named CMD_<id> whose text
// is a JSON object {"name": COMMAND, ...}, each answered by a STRING named ACK_<id> with
// {"name": COMMAND, "ok": true|false, "reason": ..., "state": ...}. <id> is 1 to 16 letters
// or digits chosen by the console, so that ACK_<id> fits the 20-character device name.
namespace needlesteer::link {

enum class CommandName { Auth, SetSchedule, Start, Pause, Resume, Stop, Reset, CorrectTip };

const char* toString(CommandName name);  // "auth", "set_schedule", ..., "correct_tip"
std::optional<CommandName> commandNameFromString(const std::string& text);

struct Command {
    std::string id;
    CommandName name = CommandName::Stop;
    nlohmann::json body;  // the whole JSON object
};

// The controller's own bounds (core/control/steering_rig.h), as the auth reply states them.
nlohmann::json limitsToJson(const ControllerLimits& limits);

// "CMD_<id>" -> id, when the device name has that form (id: 1 to 16 of [A-Za-z0-9]).
std::optional<std::string> commandId(const std::string& device);
std::string commandDevice(const std::string& id);  // "CMD_" + id
std::string ackDevice(const std::string& id);      // "ACK_" + id
std::optional<std::string> ackId(const std::string& device);
bool isValidCommandId(const std::string& id);

// Parses a command's text; on failure returns nullopt with `error` saying what was wrong.
std::optional<Command> parseCommand(const std::string& id, const std::string& text,
                                    std::string& error);
std::string formatCommand(CommandName name, const nlohmann::json& arguments = {});

// The schedule of `set_schedule`: {"plan_id": N, "segments": [{"from_mm", "to_mm",
// "duty_cycle", "direction"}, ...]}. Parsing checks every value against `limits`:
// finite numbers, 1..max_segments contiguous segments of at least min_segment_mm ending
// no deeper than max_depth_mm, duty cycles in range, direction +1 or -1.
nlohmann::json scheduleToJson(const DutyCycleSchedule& schedule);
std::optional<DutyCycleSchedule> scheduleFromJson(const nlohmann::json& json,
                                                  const ControllerLimits& limits,
                                                  std::string& error);

struct CommandReply {
    std::string id;
    std::string name;  // the command answered
    bool ok = false;
    std::string reason;                                 // why it was refused, or what it did
    std::string state;                                  // the controller state after the command
    nlohmann::json details = nlohmann::json::object();  // extra fields (auth: limits, rates)
};

std::string formatReply(const CommandReply& reply);

// The operator's (or the tracker's) measurement of the tip, `correct_tip`
// (core/control/steering_rig.h). Text: {"x_mm", "y_mm", "angle_deg", "depth_mm"}.
nlohmann::json tipCorrectionToJson(const TipCorrection& correction);
// Checks finite values, |x|, |y| within 1 m of the plane origin, depth within the limits.
std::optional<TipCorrection> tipCorrectionFromJson(const nlohmann::json& json,
                                                   const ControllerLimits& limits,
                                                   std::string& error);
std::optional<CommandReply> parseReply(const std::string& id, const std::string& text,
                                       std::string& error);

}  // namespace needlesteer::link
