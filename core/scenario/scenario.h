#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/configuration.h"
#include "core/geometry/shapes.h"

// The in-memory form of a `needlesteer.scenario/1` file (docs/scenario-format.md). Field
// names follow the file's keys; angles are kept in radians here and converted at the file.
namespace needlesteer {

struct Target {
    Eigen::Vector2d position{0.0, 0.0};
    double radius_mm = 1.0;
};

struct NeedleParameters {
    double kappa_max_per_mm = 0.0;  // identified natural curvature
    double max_depth_mm = 0.0;      // longest insertion allowed
};

// Duty-cycling parameters of section II: omega_ref, the insertion distance per cycle
// delta_s of (3), and the number n of full turns per rotation period T_rot = 2 pi n / omega.
struct DutyCycleParameters {
    double omega_ref_deg_s = 360.0;
    double delta_s_mm = 1.0;
    int turns_per_cycle = 1;
};

struct PlannerSettings {
    std::uint64_t seed = 1;
    double time_limit_s = 1.0;
    int max_iterations = 20000;
    double goal_bias = 0.1;
};

struct ScenarioEvent {
    double at_depth_mm = 0.0;
    std::variant<Eigen::Vector2d /*move_target_to*/, Obstacle /*add_obstacle*/,
                 std::string /*remove_obstacle id*/>
        action;
};

// The truth of the simulated tissue: the planner never reads it.
struct SimulationTruth {
    double kappa_max_true_per_mm = 0.0;
    double dc_curvature_exponent = 1.0;
    double initial_angle_error_deg = 0.0;
    Eigen::Vector2d initial_position_error_mm{0.0, 0.0};
    double curvature_noise = 0.0;
    double click_noise_mm = 0.5;
    double click_angle_noise_deg = 3.0;
    double tracking_noise_mm = 0.2;
    std::uint64_t seed = 1;
    std::vector<ScenarioEvent> events;
};

struct Scenario {
    std::string name;
    std::string description;
    Workspace workspace;
    std::vector<Obstacle> obstacles;
    double safety_margin_mm = 0.0;
    Configuration entry;  // q_init
    Target target;
    NeedleParameters needle;
    DutyCycleParameters duty_cycle;
    PlannerSettings planner;
    std::optional<SimulationTruth> simulation;
};

}  // namespace needlesteer
