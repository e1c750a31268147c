#include "core/session/session_event.h"

#include <array>
#include <utility>

namespace needlesteer {

namespace {

constexpr std::array<std::pair<EventKind, const char*>, 13> kNames = {{
    {EventKind::Click, "click"},
    {EventKind::ToolEdit, "tool_edit"},
    {EventKind::TipUpdate, "tip_update"},
    {EventKind::Plan, "plan"},
    {EventKind::Replan, "replan"},
    {EventKind::WorkspaceChange, "workspace_change"},
    {EventKind::TargetChange, "target_change"},
    {EventKind::Start, "start"},
    {EventKind::Pause, "pause"},
    {EventKind::Resume, "resume"},
    {EventKind::Stop, "stop"},
    {EventKind::Fault, "fault"},
    {EventKind::Log, "log"},
}};

}  // namespace

const char* eventKindName(EventKind kind) {
    for (const auto& [k, name] : kNames) {
        if (k == kind) {
            return name;
        }
    }
    return "unknown";
}

EventKind eventKindFromName(std::string_view name) {
    for (const auto& [k, n] : kNames) {
        if (name == n) {
            return k;
        }
    }
    return EventKind::Unknown;
}

}  // namespace needlesteer
