#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

// A discrete event of an insertion, as the console, the simulator and the controller
// produce it and the session records it: when (session clock, seconds), what kind, and a
// JSON object with the details (event_payloads.h builds and reads the common ones).
namespace needlesteer {

enum class EventKind : std::uint8_t {
    Click,            // an operator click on the view with the active tool
    ToolEdit,         // an edit with a click tool (workspace, obstacle, entry, target), undo, redo
    TipUpdate,        // the tip configuration fed back to the adaptive replanning (section IV-B)
    Plan,             // a path planned from scratch: arcs and duty-cycle schedule
    Replan,           // an adaptive replan of the path: arcs and duty-cycle schedule
    WorkspaceChange,  // workspace or obstacles changed (operator edit or scenario event)
    TargetChange,     // the target moved
    Start,            // insertion started
    Pause,
    Resume,
    Stop,     // insertion ended (operator stop, end of plan, or fault)
    Fault,    // a fault raised by any thread
    Log,      // a log line
    Unknown,  // read from a session written by a newer version: kept, not understood
};

struct SessionEvent {
    double t_s = 0.0;
    EventKind kind = EventKind::Log;
    std::string payload_json = "{}";  // always a JSON object
};

// The stable names stored in the database ("tip_update", "replan", ...).
const char* eventKindName(EventKind kind);
// The kind for a stored name; Unknown for a name this version does not know.
EventKind eventKindFromName(std::string_view name);

}  // namespace needlesteer
