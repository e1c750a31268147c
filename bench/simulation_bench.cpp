// Held-out study cost: how much faster than real time one tracked insertion simulates on one
// core, in the ideal world and with every effect on (the simulated webcam included). Prints,
// per run of paper-single-arc with its target moved 150 mm deep, the simulated and wall
// seconds, their ratio, and the frames rendered and tracked with the wall time each cost on
// average; then the same runs rendering whole frames (the peer: what rendering only the
// tracker's region of interest saves), and their ratio.
//
//   bench_simulation [--runs 3]

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "core/scenario/scenario_loader.h"
#include "sim/closed_loop_simulation.h"

int main(int argc, char** argv) {
    using namespace needlesteer;
    int runs = 3;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--runs") == 0 && i + 1 < argc) {
            runs = std::atoi(argv[++i]);
        } else {
            std::fprintf(stderr, "usage: bench_simulation [--runs N]\n");
            return 2;
        }
    }
    if (runs < 1 || runs > 100) {
        std::fprintf(stderr, "bench_simulation: --runs expects 1 to 100, got %d\n", runs);
        return 2;
    }
    Scenario scenario = loadScenarioFile(std::string(NEEDLESTEER_SOURCE_DIR) +
                                         "/resources/scenarios/paper-single-arc.json");
    // 150 mm deep and 20 mm to the side of the entry, in a phantom 30 mm longer.
    scenario.target.position = scenario.entry.position + Eigen::Vector2d(20.0, 150.0);
    scenario.workspace = Workspace::rect(0.0, 0.0, 100.0, 180.0);
    struct Setting {
        const char* world;
        bool whole_frames;
        const char* label;
    };
    double region_wall = 0.0, whole_wall = 0.0;
    for (const Setting setting : {Setting{"ideal", false, "ideal"}, Setting{"all", false, "all"},
                                  Setting{"all", true, "all, whole frames"}}) {
        const char* world = setting.label;
        sim::WorldEffects effects;
        std::string error;
        if (!sim::parseWorldEffects(setting.world, &effects, &error)) {
            std::fprintf(stderr, "bench_simulation: %s\n", error.c_str());
            return 1;
        }
        double sim_total = 0.0, wall_total = 0.0;
        for (int k = 0; k < runs; ++k) {
            sim::SimulationOptions options;
            options.feedback = sim::FeedbackMode::Tracking;
            options.seed = scenario.simulation->seed + static_cast<std::uint64_t>(k);
            options.effects = effects;
            options.whole_frames = setting.whole_frames;
            const sim::SimulationResult r = sim::simulateInsertion(scenario, options);
            sim_total += r.sim_time_s;
            wall_total += r.wall_time_s;
            std::printf(
                "%s, seed %llu: %.1f mm in %.1f s simulated, %.2f s wall: %.1fx real time; "
                "%ld frames tracked, %.2f ms of wall each; final error %.2f mm\n",
                world, static_cast<unsigned long long>(options.seed), r.insertion_depth_mm,
                r.sim_time_s, r.wall_time_s, r.sim_time_s / r.wall_time_s, r.frames,
                r.frames > 0 ? 1000.0 * r.wall_time_s / static_cast<double>(r.frames) : 0.0,
                r.final_error_mm);
        }
        std::printf("%s, all runs: %.1fx real time (target for every effect on: 50x)\n", world,
                    sim_total / wall_total);
        if (std::strcmp(setting.world, "all") == 0) {
            (setting.whole_frames ? whole_wall : region_wall) = wall_total;
        }
    }
    std::printf(
        "every effect on: rendering the region of interest is %.1fx faster than "
        "rendering whole frames\n",
        whole_wall / region_wall);
    return 0;
}
