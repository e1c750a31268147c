// Held-out study cost: how much faster than real time one tracked insertion simulates on one
// core, in the ideal world and with every effect on (the simulated webcam included). Prints,
// per run of paper-single-arc (a 120 mm insertion), the simulated and wall seconds, their
// ratio, and the frames rendered and tracked with the wall time each cost on average.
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
    const Scenario scenario = loadScenarioFile(std::string(NEEDLESTEER_SOURCE_DIR) +
                                               "/resources/scenarios/paper-single-arc.json");
    for (const char* world : {"ideal", "all"}) {
        sim::WorldEffects effects;
        std::string error;
        if (!sim::parseWorldEffects(world, &effects, &error)) {
            std::fprintf(stderr, "bench_simulation: %s\n", error.c_str());
            return 1;
        }
        double sim_total = 0.0, wall_total = 0.0;
        for (int k = 0; k < runs; ++k) {
            sim::SimulationOptions options;
            options.feedback = sim::FeedbackMode::Tracking;
            options.seed = scenario.simulation->seed + static_cast<std::uint64_t>(k);
            options.effects = effects;
            const sim::SimulationResult r = sim::simulateInsertion(scenario, options);
            sim_total += r.sim_time_s;
            wall_total += r.wall_time_s;
            std::printf(
                "%-5s seed %llu: %.1f mm in %.1f s simulated, %.2f s wall: %.1fx real time; "
                "%ld frames tracked, %.2f ms of wall each; final error %.2f mm\n",
                world, static_cast<unsigned long long>(options.seed), r.insertion_depth_mm,
                r.sim_time_s, r.wall_time_s, r.sim_time_s / r.wall_time_s, r.frames,
                r.frames > 0 ? 1000.0 * r.wall_time_s / static_cast<double>(r.frames) : 0.0,
                r.final_error_mm);
        }
        std::printf("%-5s all runs: %.1fx real time (target for every effect on: 50x)\n", world,
                    sim_total / wall_total);
    }
    return 0;
}
