// `needlesteer simulate SCENARIO.json --feedback none|operator|tracking [--runs N] [--seed S]
//  [--record DIR] [--json] [--realtime] [--config RIG.json] [--tissue EFFECTS]`: the paper's
//  experiment in simulation, run by the console's own insertion procedure
//  (sim/closed_loop_simulation.h).
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <mutex>
#include <ostream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/args/arguments.h"
#include "app/cli/interrupt_signal.h"
#include "app/cli/parallel_runs.h"
#include "app/cli/result_plot.h"
#include "app/cli/run_summary.h"
#include "app/cli/shard.h"
#include "core/common/output_path.h"
#include "core/scenario/scenario_error.h"
#include "core/scenario/scenario_loader.h"
#include "hw/config/rig_config.h"
#include "sim/closed_loop_simulation.h"
#include "sim/simulation_recording.h"

namespace needlesteer::cli {

int runSimulate(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

namespace {

Arguments simulateArguments() {
    Arguments a;
    a.option("feedback", true, "none | operator | tracking (required)")
        .option("runs", true, "number of runs, seeds S..S+N-1 (default 1)")
        .option("shard", true,
                "K/N: only the runs i (0-based) with i mod N = K - 1; the union of the shards "
                "K = 1..N is the unsharded study, run for run (needlesteer results merge)")
        .option("seed", true,
                "first seed of the simulation's random draws (default: the "
                "scenario's simulation.seed)")
        .option("record", true, "record each run as a session in DIR")
        .option("json", false, "one JSON object per run, then a summary line with --runs")
        .option("realtime", false, "pace the simulation to the wall clock")
        .option("jobs", true, "parallel runs (default: all cores)")
        .option("plot", true, "write a PNG of the runs: paths on the plane and error against depth")
        .option("config", true,
                "the rig configuration to simulate (docs/rig-configuration.md; default: the "
                "console's default)")
        .option("planner-latency-ms", true,
                "how long the planner takes to answer, in simulated time (default 0: by the "
                "procedure's next step)")
        .option("all-frames", false,
                "tracking: render and track every camera frame, even those in which the "
                "needle has not advanced 0.1 mm")
        .option("inject", true,
                "faults: stuck-joint:J@T, encoder-noise:DEG@T+D, latency:MS@T+D, "
                "drop-frames:PCT@T+D, frozen-camera@T+D, planner-hang@T+D, stop@T "
                "(comma-separated; T in s, or Tmm of depth; D in s), or random (one per run, "
                "drawn from its seed)")
        .option("stall-policy", true,
                "a camera silent for 1 s: pause (ends the run) or continue on the model "
                "(default: the rig configuration's camera.stall_policy, pause)")
        .option("approach", true,
                "how plans meet the target: straight (turn early, then straight; default) or "
                "arc (the paper's single arc); overrides the scenario's planner.approach")
        .option("tissue", true,
                "the simulated world's effects: ideal (none), all, or a list of torsion, slip, "
                "misalignment, regions, arm, laws (per-run draws), webcam (default: the "
                "scenario's simulation block and the measured arm; docs/simulation.md)")
        .option("steering-reserve", true,
                "the fraction of kappa_max plans leave in hand, 0 to 0.5 (default 0: plans use "
                "all of it, as the paper's do; docs/planner.md)")
        .option("align-bevel", false,
                "run the bevel alignment on each run's simulated camera first and configure its "
                "correction (needle.bevel_roll_deg)")
        .option("help", false, "show this help");
    return a;
}

nlohmann::json drawnJson(const std::vector<DrawnValue>& drawn) {
    nlohmann::json out = nlohmann::json::object();
    for (const DrawnValue& d : drawn) {
        out[d.key] = d.value;
    }
    return out;
}

nlohmann::json runJson(long run, const sim::SimulationResult& r) {
    return {{"run", run},
            {"feedback", sim::toString(r.feedback)},
            {"seed", r.seed},
            {"drawn", drawnJson(r.drawn)},
            {"final_error_mm", r.final_error_mm},
            {"out_of_plane_mm", r.out_of_plane_mm},
            {"arc_length_mm", r.arc_length_mm},
            {"reached", r.reached},
            {"updates", r.updates},
            {"replans", r.replans},
            {"frames", r.frames},
            {"curvature_ratio", r.curvature_ratio},
            {"insertion_depth_mm", r.insertion_depth_mm},
            {"min_clearance_mm", r.min_clearance_mm},
            {"collided", r.collided},
            {"sim_time_s", r.sim_time_s},
            {"wall_time_s", r.wall_time_s},
            {"end_reason", r.end_reason},
            {"injected", r.injected},
            {"faults", r.faults},
            {"stop_cycles", r.stop_cycles},
            {"hold_joint_motion_deg", r.hold_joint_motion_deg},
            {"hold_depth_change_mm", r.hold_depth_change_mm}};
}

nlohmann::json toJson(long run, const sim::SimulationResult& r) {
    nlohmann::json j = runJson(run, r);
    if (r.bevel_correction_deg) {
        j["bevel_correction_deg"] = *r.bevel_correction_deg;
        if (!r.bevel_alignment_refused.empty()) {
            j["bevel_alignment_refused"] = r.bevel_alignment_refused;
        }
    }
    return j;
}

}  // namespace

int runSimulate(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    Arguments a = simulateArguments();
    sim::SimulationOptions options;
    std::string plot_path;
    std::filesystem::path record_dir;
    Scenario scenario;
    long runs = 1;
    long jobs = 1;
    Shard shard;
    bool random_injection = false;
    try {
        a.parse(args);
        if (a.has("help")) {
            out << "Usage: needlesteer simulate SCENARIO.json --feedback MODE [options]\n"
                << a.help();
            return 0;
        }
        if (a.positional().size() != 1) {
            throw UsageError("simulate: expected one scenario file, got " +
                             std::to_string(a.positional().size()));
        }
        const auto feedback = a.value("feedback");
        if (!feedback || !sim::parseFeedbackMode(*feedback, &options.feedback)) {
            throw UsageError("simulate: --feedback expects none, operator or tracking" +
                             (feedback ? ", got '" + *feedback + "'" : std::string()));
        }
        runs = a.integer("runs", 1);
        if (runs < 1 || runs > 100000) {
            throw UsageError("simulate: --runs expects a whole number from 1 to 100000");
        }
        if (const auto text = a.value("shard")) {
            shard = parseShard(*text, "simulate");
        }
        jobs = a.integer("jobs", std::max(1U, std::thread::hardware_concurrency()), 1, 256);
        if (const auto dir = a.value("record")) {
            record_dir = *dir;
            std::error_code ec;
            std::filesystem::create_directories(record_dir, ec);
            if (ec || !std::filesystem::is_directory(record_dir)) {
                throw UsageError("simulate: --record: cannot create the directory " + *dir + " (" +
                                 ec.message() + "); expected a writable directory");
            }
        }
        scenario = loadScenarioFile(a.positional().front());
        if (const auto approach = a.value("approach");
            approach && !parsePlanApproach(*approach, &scenario.planner.approach)) {
            throw UsageError("simulate: --approach expects straight or arc, got '" + *approach +
                             "'");
        }
        const long seed = a.integer(
            "seed", scenario.simulation ? static_cast<long>(scenario.simulation->seed) : 1);
        if (seed < 0) {
            throw UsageError("simulate: --seed expects a whole number >= 0");
        }
        options.seed = static_cast<std::uint64_t>(seed);
        options.realtime = a.has("realtime");
        options.align_bevel = a.has("align-bevel");
        if (a.has("plot")) {
            plot_path = *a.value("plot");
            std::vector<std::string> inputs = a.positional();
            if (const auto config = a.value("config")) {
                inputs.push_back(*config);
            }
            if (const std::string input = inputOverwrittenBy(plot_path, inputs); !input.empty()) {
                throw UsageError("simulate: --plot " + plot_path + " would overwrite the input " +
                                 input + "; expected an output elsewhere");
            }
            options.keep_traces = true;
        }
        if (const auto config = a.value("config")) {
            try {
                options.rig = loadRigConfigFile(*config);
                options.rig_duty_cycle_overrides_scenario = true;
            } catch (const RigConfigError& e) {
                throw UsageError(std::string("simulate: --config: ") + e.what());
            }
        }
        options.policy.camera_stall = options.rig.camera.stall_policy;
        if (const auto policy = a.value("stall-policy")) {
            if (*policy != "pause" && *policy != "continue") {
                throw UsageError("simulate: --stall-policy expects pause or continue, got '" +
                                 *policy + "'");
            }
            options.policy.camera_stall =
                *policy == "continue" ? CameraStallPolicy::Continue : CameraStallPolicy::Pause;
        }
        const double latency_ms = a.number("planner-latency-ms", 0.0);
        if (!(latency_ms >= 0.0 && latency_ms <= 60000.0)) {
            throw UsageError(
                "simulate: --planner-latency-ms expects a number from 0 to 60000, "
                "got " +
                *a.value("planner-latency-ms"));
        }
        options.planner_latency_s = latency_ms / 1000.0;
        const double reserve =
            a.number("steering-reserve", options.policy.steering_reserve, ValueRange{0.0, 0.5});
        options.policy.steering_reserve = reserve;
        if (const auto inject = a.value("inject"); inject && *inject == "random") {
            random_injection = true;
        } else if (inject) {
            try {
                options.injections = sim::parseInjectedFaults(*inject);
            } catch (const std::invalid_argument& e) {
                throw UsageError(std::string("simulate: ") + e.what());
            }
        }
        if (a.has("all-frames")) {
            options.min_frame_depth_step_mm = 0.0;
        }
        if (const auto tissue = a.value("tissue")) {
            sim::WorldEffects effects;
            std::string error;
            if (!sim::parseWorldEffects(*tissue, &effects, &error)) {
                throw UsageError("simulate: --tissue: " + error);
            }
            options.effects = effects;
        }
    } catch (const UsageError& e) {
        err << e.what() << "\n";
        return 2;
    } catch (const ScenarioError& e) {
        err << e.what() << "\n";
        return 2;
    }

    const bool json = a.has("json");
    // This shard's runs (all of them without --shard).
    std::vector<long> indices;
    for (long i = 0; i < runs; ++i) {
        if (shard.takes(i)) {
            indices.push_back(i);
        }
    }
    const long count = static_cast<long>(indices.size());
    const bool progress = count > 1 && isatty(STDERR_FILENO) == 1;
    std::vector<sim::SimulationResult> results(indices.size());
    std::vector<std::string> failures(indices.size());
    std::vector<char> finished(indices.size(), 0);
    const InterruptSignal interrupt;
    options.interrupt = &interrupt.flag();
    std::atomic<long> next{0};
    std::atomic<long> done{0};
    std::mutex progress_mutex;
    // Runs are independent and deterministic (seeded draws, planning bounded by iterations,
    // never by the clock), so running them in parallel gives the sequential results.
    auto worker = [&] {
        for (long j = next++; j < count && !interrupt.raised(); j = next++) {
            const long i = indices[static_cast<std::size_t>(j)];
            sim::SimulationOptions o = options;
            o.seed = options.seed + static_cast<std::uint64_t>(i);
            if (random_injection) {
                o.injections = {sim::randomInjectedFault(o.seed, scenario)};
            }
            if (!record_dir.empty()) {
                o.record_file = sim::simulationSessionFile(record_dir, scenario.name,
                                                           sim::toString(o.feedback), o.seed)
                                    .string();
            }
            try {
                results[static_cast<std::size_t>(j)] = sim::simulateInsertion(scenario, o);
                finished[static_cast<std::size_t>(j)] = 1;
            } catch (const std::exception& e) {
                failures[static_cast<std::size_t>(j)] = e.what();
            }
            const long d = ++done;
            if (progress) {
                std::lock_guard<std::mutex> lock(progress_mutex);
                err << "\rrun " << d << " of " << count << std::flush;
            }
        }
    };
    const long threads = options.realtime ? 1 : std::max(1L, std::min(jobs, count));
    runOnThreads(threads, worker);
    if (progress) {
        err << "\n";
    }

    std::vector<nlohmann::json> lines;
    long interrupted_runs = 0;
    for (std::size_t j = 0; j < results.size(); ++j) {
        const long i = indices[j];
        if (failures[j].empty() && !finished[j]) {
            continue;  // never started: the signal came first
        }
        if (!failures[j].empty()) {
            err << "simulate: run " << i << " (seed "
                << options.seed + static_cast<std::uint64_t>(i)
                << ") could not run: " << failures[j] << "\n";
            return 1;
        }
        const auto& r = results[j];
        lines.push_back(toJson(i, r));
        if (json) {
            out << lines.back().dump() << "\n";
        } else {
            out << "run " << i << " seed " << r.seed << ": final error " << std::fixed
                << std::setprecision(2) << r.final_error_mm << " mm, "
                << (r.reached ? "reached" : "not reached") << ", " << r.updates << " updates, "
                << r.replans << " replans, depth " << r.insertion_depth_mm << " mm, end "
                << r.end_reason << (r.collided ? ", COLLIDED" : "")
                << (r.injected.empty() ? "" : ", injected " + r.injected) << ", " << r.sim_time_s
                << " s simulated in " << r.wall_time_s << " s\n";
        }
        interrupted_runs += r.end_reason == "stopped: interrupted" ? 1 : 0;
    }
    if (interrupt.raised()) {
        // No summary, no plot: the runs that ran are above, each session closed with its
        // reason; a partial study must not read as a whole one.
        err << "simulate: interrupted by " << interrupt.signalName() << ": "
            << static_cast<long>(lines.size()) - interrupted_runs << " of " << count
            << " run(s) finished, " << interrupted_runs
            << " stopped mid-insertion (needle held, session closed)\n";
        return interrupt.exitCode();
    }
    if (!plot_path.empty()) {
        std::string plot_error;
        if (!sim::plotRuns(scenario, options.feedback, results, plot_path, &plot_error)) {
            err << "simulate: " << plot_error << "\n";
            return 1;
        }
    }
    if (runs > 1) {
        nlohmann::json summary = runSummary(lines);
        if (!shard.whole()) {
            summary["shard"] = shard.text();
        }
        if (options.effects) {
            summary["tissue"] = sim::toString(*options.effects);
        }
        out << (json ? summary.dump() : "summary: " + summary.dump()) << "\n";
    }
    return 0;
}

}  // namespace needlesteer::cli
