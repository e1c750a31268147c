// bench_loop: the real-time loop at 1 kHz on the simulated rig for 60 s (an insertion at
// DC = 0.5 running the whole time), with a consumer thread draining the telemetry as the
// console would. Prints the wake-up latency p50/p99/max, the jitter, the overruns and the
// cycle's own work time p50/p99 (target p99 < 20 us, so that every overrun is the operating
// system's, not the cycle's). Nothing is asserted: these machines are not real-time.
//
//   bench_loop [--seconds S] [--rate HZ] [--late-limit S]
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <thread>

#include "core/control/faults.h"
#include "core/scenario/scenario_loader.h"
#include "hw/robot/robot.h"
#include "hw/robot/steering_loop.h"
#include "hw/rt/realtime_loop.h"
#include "hw/simulated/simulated_rig.h"

namespace {

double argument(int argc, char** argv, const char* name, double fallback) {
    for (int i = 1; i + 1 < argc; ++i) {
        if (std::strcmp(argv[i], name) == 0) {
            return std::atof(argv[i + 1]);
        }
    }
    return fallback;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace needlesteer;
    const double seconds = argument(argc, argv, "--seconds", 60.0);
    const double rate = argument(argc, argv, "--rate", 1000.0);
    const double late_limit = argument(argc, argv, "--late-limit", 0.05);

    const Scenario scenario = loadScenarioFile(std::string(NEEDLESTEER_SOURCE_DIR) +
                                               "/resources/scenarios/paper-single-arc.json");
    SimulatedRig rig(scenario);
    Robot robot(rig);
    robot.configure();
    robot.activate();
    SteeringCycle cycle(rig.arm(), rig.steeringConfig());
    auto channels = std::make_unique<SteeringChannels>();
    SteeringLoop steering(robot, cycle, *channels);
    DutyCycleSchedule schedule;
    schedule.segments[0] = {0.0, 150.0, 0.5, 1};
    schedule.count = 1;
    channels->schedule.publish(schedule);
    channels->commands.tryPush(SteeringCommand::Start);

    LoopOptions options;
    options.rate_hz = rate;
    options.late_wakeup_limit_s = late_limit;
    RealtimeLoop loop(steering, options);

    std::atomic<bool> done{false};
    std::uint64_t drained = 0;
    std::uint32_t faults_seen = 0;
    std::thread consumer([&] {
        while (!done.load()) {
            channels->telemetry.drain([&](const TelemetrySample& s) {
                ++drained;
                faults_seen |= s.fault_flags;
            });
            std::this_thread::sleep_for(std::chrono::milliseconds(33));  // a 30 Hz GUI
        }
    });

    std::printf(
        "bench_loop: %.0f Hz for %.0f s on the simulated rig (late-wake-up fault limit "
        "%.0f ms)\n",
        rate, seconds, late_limit * 1e3);
    loop.start();
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
    loop.stop();
    done.store(true);
    consumer.join();

    const LoopStatistics s = loop.statistics();
    std::printf("real-time settings: %s\n", loop.realtimeWarning().empty()
                                                ? "SCHED_FIFO and mlockall granted"
                                                : loop.realtimeWarning().c_str());
    std::printf(
        "cycles %llu, period mean %.4f ms, overruns (skipped deadlines) %llu, "
        "wake-ups later than the limit %llu\n",
        static_cast<unsigned long long>(s.cycles), s.period_mean_s * 1e3,
        static_cast<unsigned long long>(s.overruns),
        static_cast<unsigned long long>(s.late_wakeups));
    std::printf("wake-up latency: p50 %.1f us, p99 %.1f us, max %.1f us\n",
                s.wake_latency_p50_s * 1e6, s.wake_latency_p99_s * 1e6, s.wake_latency_max_s * 1e6);
    std::printf("period jitter |dt - T|: p50 %.1f us, p99 %.1f us, max %.1f us\n",
                s.jitter_p50_s * 1e6, s.jitter_p99_s * 1e6, s.jitter_max_s * 1e6);
    std::printf(
        "cycle work (read rig, FSM, PID, write, telemetry): p50 %.2f us, p99 %.2f us, "
        "max %.1f us (target p99 < 20 us)\n",
        s.work_p50_s * 1e6, s.work_p99_s * 1e6, s.work_max_s * 1e6);
    std::printf("telemetry drained %llu samples, dropped %zu; insertion depth %.2f mm; faults: ",
                static_cast<unsigned long long>(drained), channels->telemetry.dropped(),
                cycle.depthMm());
    if (faults_seen == 0) {
        std::printf("none\n");
    } else {
        for (const Fault f : kAllFaults) {
            if (hasFault(faults_seen, f)) {
                std::printf("[%s] ", toString(f));
            }
        }
        std::printf("\n");
    }
    return 0;
}
