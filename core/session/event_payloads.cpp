#include "core/session/event_payloads.h"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "core/common/angles.h"

namespace needlesteer {

namespace {

using nlohmann::json;

json point(const Eigen::Vector2d& p) {
    return json::array({p.x(), p.y()});
}

Eigen::Vector2d readPoint(const json& j) {
    return {j.at(0).get<double>(), j.at(1).get<double>()};
}

json configurationJson(const Configuration& q) {
    return {{"position", point(q.position)}, {"angle_deg", radToDeg(q.angle_rad)}};
}

Configuration readConfiguration(const json& j) {
    Configuration q;
    q.position = readPoint(j.at("position"));
    q.angle_rad = degToRad(j.at("angle_deg").get<double>());
    return q;
}

json polygonJson(const Polygon& polygon) {
    json vertices = json::array();
    for (const auto& v : polygon.vertices) {
        vertices.push_back(point(v));
    }
    return vertices;
}

Polygon readPolygon(const json& j) {
    Polygon polygon;
    for (const auto& v : j) {
        polygon.vertices.push_back(readPoint(v));
    }
    return polygon;
}

// The scenario file's forms (docs/scenario-format.md).
json workspaceJson(const Workspace& workspace) {
    if (workspace.is_rect && workspace.polygon.vertices.size() == 4) {
        const auto& v = workspace.polygon.vertices;
        return {{"rect", {v[0].x(), v[0].y(), v[2].x(), v[2].y()}}};
    }
    return {{"polygon", polygonJson(workspace.polygon)}};
}

Workspace readWorkspace(const json& j) {
    if (j.contains("rect")) {
        const json& r = j.at("rect");
        return Workspace::rect(r.at(0).get<double>(), r.at(1).get<double>(), r.at(2).get<double>(),
                               r.at(3).get<double>());
    }
    Workspace workspace;
    workspace.polygon = readPolygon(j.at("polygon"));
    return workspace;
}

json obstacleJson(const Obstacle& obstacle) {
    json j = {{"id", obstacle.id}};
    if (const auto* circle = std::get_if<Circle>(&obstacle.shape)) {
        j["circle"] = {{"center", point(circle->center)}, {"radius", circle->radius}};
    } else {
        j["polygon"] = polygonJson(std::get<Polygon>(obstacle.shape));
    }
    return j;
}

Obstacle readObstacle(const json& j) {
    Obstacle obstacle;
    obstacle.id = j.value("id", std::string());
    if (j.contains("circle")) {
        const json& c = j.at("circle");
        obstacle.shape = Circle{readPoint(c.at("center")), c.at("radius").get<double>()};
    } else {
        obstacle.shape = readPolygon(j.at("polygon"));
    }
    return obstacle;
}

std::vector<Obstacle> readObstacles(const json& j) {
    std::vector<Obstacle> obstacles;
    for (const auto& o : j) {
        try {
            obstacles.push_back(readObstacle(o));
        } catch (const json::exception&) {
            // An unreadable obstacle is left out of the drawing, not a reason to drop all.
        }
    }
    return obstacles;
}

json targetJson(const Target& target) {
    return {{"position", point(target.position)}, {"radius_mm", target.radius_mm}};
}

Target readTarget(const json& j) {
    Target target;
    target.position = readPoint(j.at("position"));
    target.radius_mm = j.value("radius_mm", 1.0);
    return target;
}

json parseObject(const std::string& text) {
    json j = json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object()) {
        return json();
    }
    return j;
}

SessionEvent makeEvent(double t_s, EventKind kind, const json& payload) {
    return SessionEvent{t_s, kind, payload.dump()};
}

}  // namespace

RecordedPlan recordedPlan(const Plan& plan, const DutyCycleSchedule& schedule,
                          const std::string& reason, double planning_time_ms) {
    RecordedPlan recorded;
    recorded.plan_id = plan.id;
    recorded.reason = reason;
    recorded.planning_time_ms = planning_time_ms;
    recorded.schedule = schedule;
    for (const Arc& arc : plan.arcs) {
        recorded.arcs.push_back(RecordedArc{arc.start, arc.kappa, arc.length});
    }
    return recorded;
}

SessionEvent planEvent(double t_s, const RecordedPlan& plan, bool is_replan) {
    json arcs = json::array();
    for (const auto& arc : plan.arcs) {
        arcs.push_back({{"start", configurationJson(arc.start)},
                        {"kappa_per_mm", arc.kappa_per_mm},
                        {"length_mm", arc.length_mm}});
    }
    json segments = json::array();
    for (int i = 0; i < plan.schedule.count; ++i) {
        const auto& s = plan.schedule.segments[static_cast<std::size_t>(i)];
        segments.push_back({{"from_depth_mm", s.from_depth_mm},
                            {"to_depth_mm", s.to_depth_mm},
                            {"duty_cycle", s.duty_cycle},
                            {"direction", s.direction}});
    }
    return makeEvent(t_s, is_replan ? EventKind::Replan : EventKind::Plan,
                     {{"plan_id", plan.plan_id},
                      {"reason", plan.reason},
                      {"planning_time_ms", plan.planning_time_ms},
                      {"arcs", arcs},
                      {"schedule", {{"plan_id", plan.schedule.plan_id}, {"segments", segments}}}});
}

namespace {
// A plan id is a whole number >= 0; anything else (-1.5, 1e300) reads as `fallback` rather
// than an undefined conversion (found by fuzz/session_event_fuzz.cpp's inputs).
std::uint64_t readPlanId(const json& object, std::uint64_t fallback) {
    if (!object.contains("plan_id")) {
        return fallback;
    }
    const json& v = object.at("plan_id");
    if (v.is_number_unsigned()) {
        return v.get<std::uint64_t>();
    }
    if (v.is_number_integer() && v.get<std::int64_t>() >= 0) {
        return static_cast<std::uint64_t>(v.get<std::int64_t>());
    }
    return fallback;
}
}  // namespace

std::optional<RecordedPlan> parsePlanPayload(const std::string& payload_json) {
    const json j = parseObject(payload_json);
    if (!j.is_object() || !j.contains("arcs")) {
        return std::nullopt;
    }
    try {
        RecordedPlan plan;
        plan.plan_id = readPlanId(j, 0);
        plan.reason = j.value("reason", std::string());
        plan.planning_time_ms = j.value("planning_time_ms", 0.0);
        for (const auto& a : j.at("arcs")) {
            plan.arcs.push_back(RecordedArc{readConfiguration(a.at("start")),
                                            a.at("kappa_per_mm").get<double>(),
                                            a.at("length_mm").get<double>()});
        }
        if (j.contains("schedule")) {
            const json& s = j.at("schedule");
            plan.schedule.plan_id = readPlanId(s, plan.plan_id);
            for (const auto& seg : s.at("segments")) {
                if (plan.schedule.count >= DutyCycleSchedule::kCapacity) {
                    break;
                }
                auto& out = plan.schedule.segments[static_cast<std::size_t>(plan.schedule.count++)];
                out.from_depth_mm = seg.at("from_depth_mm").get<double>();
                out.to_depth_mm = seg.at("to_depth_mm").get<double>();
                out.duty_cycle = seg.at("duty_cycle").get<double>();
                // Any number converts to int without overflow: only the sign matters.
                const json& d = seg.contains("direction") ? seg.at("direction") : json(1);
                out.direction = d.get<double>() < 0.0 ? -1 : 1;
            }
        }
        return plan;
    } catch (const json::exception&) {
        return std::nullopt;
    }
}

std::vector<Eigen::Vector2d> planPolyline(const RecordedPlan& plan, double step_mm) {
    std::vector<Eigen::Vector2d> points;
    step_mm = std::max(step_mm, 1e-3);
    for (const auto& arc : plan.arcs) {
        const double x0 = arc.start.position.x();
        const double y0 = arc.start.position.y();
        const double phi0 = arc.start.angle_rad;
        const double k = arc.kappa_per_mm;
        const int steps = std::max(1, static_cast<int>(std::ceil(arc.length_mm / step_mm)));
        for (int i = (points.empty() ? 0 : 1); i <= steps; ++i) {
            const double s = arc.length_mm * i / steps;
            // Unicycle model of section II integrated in closed form: dphi/ds = kappa,
            // (dx, dy)/ds = (cos phi, sin phi).
            if (std::abs(k) < 1e-12) {
                points.emplace_back(x0 + s * std::cos(phi0), y0 + s * std::sin(phi0));
            } else {
                const double phi = phi0 + k * s;
                points.emplace_back(x0 + (std::sin(phi) - std::sin(phi0)) / k,
                                    y0 - (std::cos(phi) - std::cos(phi0)) / k);
            }
        }
    }
    return points;
}

SessionEvent tipUpdateEvent(double t_s, const Configuration& tip, const std::string& source) {
    json payload = configurationJson(tip);
    payload["source"] = source;
    return makeEvent(t_s, EventKind::TipUpdate, payload);
}

std::optional<RecordedTipUpdate> parseTipUpdatePayload(const std::string& payload_json) {
    const json j = parseObject(payload_json);
    if (!j.is_object()) {
        return std::nullopt;
    }
    try {
        return RecordedTipUpdate{readConfiguration(j), j.value("source", std::string())};
    } catch (const json::exception&) {
        return std::nullopt;
    }
}

SessionEvent runEvent(double t_s, EventKind kind, const std::string& reason,
                      std::optional<double> final_error_mm) {
    json payload = {{"reason", reason}};
    if (final_error_mm) {
        payload["final_error_mm"] = *final_error_mm;
    }
    return makeEvent(t_s, kind, payload);
}

SessionEvent faultEvent(double t_s, const std::string& code, const std::string& message) {
    return makeEvent(t_s, EventKind::Fault, {{"code", code}, {"message", message}});
}

SessionEvent logEvent(double t_s, const std::string& level, const std::string& message) {
    return makeEvent(t_s, EventKind::Log, {{"level", level}, {"message", message}});
}

SessionEvent toolEvent(double t_s, EventKind kind, const std::string& tool,
                       const std::string& action, std::optional<Eigen::Vector2d> at_mm) {
    json payload = {{"tool", tool}, {"action", action}};
    if (at_mm) {
        payload["at_mm"] = point(*at_mm);
    }
    return makeEvent(t_s, kind, payload);
}

SessionEvent beforeStart(SessionEvent event, double seconds_before_start) {
    event.t_s = 0.0;
    json payload = json::parse(event.payload_json, nullptr, false);
    if (payload.is_object()) {
        payload["before_start_s"] = seconds_before_start;
        event.payload_json = payload.dump();
    }
    return event;
}

SessionEvent workspaceChangeEvent(double t_s, const Workspace& workspace,
                                  const std::vector<Obstacle>& obstacles, double safety_margin_mm) {
    json list = json::array();
    for (const auto& o : obstacles) {
        list.push_back(obstacleJson(o));
    }
    return makeEvent(t_s, EventKind::WorkspaceChange,
                     {{"workspace", workspaceJson(workspace)},
                      {"obstacles", list},
                      {"safety_margin_mm", safety_margin_mm}});
}

SessionEvent targetChangeEvent(double t_s, const Target& target) {
    return makeEvent(t_s, EventKind::TargetChange, {{"target", targetJson(target)}});
}

RecordedScene sceneFromScenarioJson(const std::string& scenario_json) {
    RecordedScene scene;
    const json j = parseObject(scenario_json);
    if (!j.is_object()) {
        return scene;
    }
    try {
        scene.workspace = readWorkspace(j.at("workspace"));
        scene.entry = readConfiguration(j.at("entry"));
        scene.target = readTarget(j.at("target"));
        scene.valid = true;
    } catch (const json::exception&) {
        scene.valid = false;
    }
    try {
        if (j.contains("obstacles")) {
            scene.obstacles = readObstacles(j.at("obstacles"));
        }
        scene.safety_margin_mm = j.value("safety_margin_mm", 0.0);
    } catch (const json::exception&) {
        scene.obstacles.clear();
    }
    return scene;
}

void applySceneEvent(RecordedScene& scene, const SessionEvent& event) {
    if (event.kind != EventKind::WorkspaceChange && event.kind != EventKind::TargetChange) {
        return;
    }
    const json j = parseObject(event.payload_json);
    if (!j.is_object()) {
        return;
    }
    try {
        if (event.kind == EventKind::TargetChange) {
            scene.target = readTarget(j.at("target"));
            return;
        }
        if (j.contains("workspace")) {
            scene.workspace = readWorkspace(j.at("workspace"));
        }
        if (j.contains("obstacles")) {
            scene.obstacles = readObstacles(j.at("obstacles"));
        }
        scene.safety_margin_mm = j.value("safety_margin_mm", scene.safety_margin_mm);
    } catch (const json::exception&) {
        // A malformed change is ignored: the overlay keeps the last scene it could read.
    }
}

}  // namespace needlesteer
