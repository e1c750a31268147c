// bench_planner: the Arc-based RRT against OMPL's RRT on a forward-only Dubins state space,
// on every example scenario, plus the adaptive replanning from mid-insertion tips. Prints
// medians, p90s, success rates and ratios ("Performance"). Never run by ctest.
//
// Same problem for both: workspace, obstacles and safety margin through the same state
// validity checker, goal = the target disc (OMPL samples it with any heading, so its goal
// bias works), 1 s per trial, goal bias from the scenario. OMPL checks motions every 0.5 mm
// of Dubins path; ours checks arcs exactly. OMPL has no insertion-depth limit (which only
// makes its problem easier). Debian's OMPL 1.5.2 keeps its assertions, and DubinsStateSpace
// can abort on some state pairs, so every OMPL trial runs in a forked child: an abort counts
// as a failed trial.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/common/angles.h"
#include "core/geometry/polygon.h"
#include "core/planning/adaptive_replanner.h"
#include "core/planning/arc_rrt_planner.h"
#include "core/planning/path_validator.h"
#include "core/planning/validity_checker.h"
#include "core/scenario/scenario_loader.h"

#ifdef NEEDLESTEER_HAVE_OMPL
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#endif

namespace {

using namespace needlesteer;

constexpr int kTrials = 100;
constexpr double kTimeLimitS = 1.0;

struct Trial {
    bool success = false;
    double ms = 0.0;
};

struct Stats {
    double median = NAN;
    double p90 = NAN;
    double success_rate = 0.0;
};

double percentile(std::vector<double> v, double q) {
    if (v.empty()) {
        return NAN;
    }
    std::sort(v.begin(), v.end());
    const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
    return v[std::min(v.size() - 1, rank == 0 ? 0 : rank - 1)];
}

// Time statistics over all trials (a failed trial counts with the time it took, at least the
// time limit for a timeout), success rate over all trials.
Stats summarise(const std::vector<Trial>& trials) {
    std::vector<double> times;
    int ok = 0;
    for (const Trial& t : trials) {
        times.push_back(t.ms);
        ok += t.success ? 1 : 0;
    }
    return {percentile(times, 0.5), percentile(times, 0.9),
            trials.empty() ? 0.0 : static_cast<double>(ok) / static_cast<double>(trials.size())};
}

std::vector<Trial> runArcRrt(const PlanningProblem& base, int* invalid) {
    std::vector<Trial> trials;
    *invalid = 0;
    for (int seed = 1; seed <= kTrials; ++seed) {
        PlanningProblem p = base;
        p.settings.seed = static_cast<std::uint64_t>(seed);
        p.settings.time_limit_s = kTimeLimitS;
        p.settings.max_iterations = 1 << 30;
        const PlanResult r = ArcRrtPlanner().solve(p);
        if (r.success && !validatePath(p, r.plan, p.safety_margin_mm).valid) {
            ++*invalid;
        }
        trials.push_back({r.success, r.planning_time_ms});
    }
    return trials;
}

#ifdef NEEDLESTEER_HAVE_OMPL
namespace ob = ompl::base;
namespace og = ompl::geometric;

// The target disc, sampled at its centre with any heading.
class TargetRegion : public ob::GoalSampleableRegion {
  public:
    TargetRegion(const ob::SpaceInformationPtr& si, Eigen::Vector2d target, double radius)
        : ob::GoalSampleableRegion(si), target_(std::move(target)) {
        setThreshold(radius);
    }
    double distanceGoal(const ob::State* st) const override {
        const auto* s = st->as<ob::SE2StateSpace::StateType>();
        return std::hypot(s->getX() - target_.x(), s->getY() - target_.y());
    }
    void sampleGoal(ob::State* st) const override {
        auto* s = st->as<ob::SE2StateSpace::StateType>();
        s->setXY(target_.x(), target_.y());
        s->setYaw(rng_.uniformReal(-kPi, kPi));
    }
    unsigned int maxSampleCount() const override { return 1000000U; }

  private:
    Eigen::Vector2d target_;
    mutable ompl::RNG rng_;
};

Trial omplTrialInThisProcess(const PlanningProblem& p, int seed) {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed));
    auto space = std::make_shared<ob::DubinsStateSpace>(1.0 / p.kappa_max_per_mm, false);
    ob::RealVectorBounds bounds(2);
    const BoundingBox box = boundingBox(p.workspace.polygon);
    bounds.setLow(0, box.min.x());
    bounds.setHigh(0, box.max.x());
    bounds.setLow(1, box.min.y());
    bounds.setHigh(1, box.max.y());
    space->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    auto checker =
        std::make_shared<StateValidityChecker>(p.workspace, p.obstacles, p.safety_margin_mm);
    si->setStateValidityChecker([checker](const ob::State* st) {
        const auto* s = st->as<ob::SE2StateSpace::StateType>();
        return checker->isValid(Eigen::Vector2d(s->getX(), s->getY()));
    });
    si->setStateValidityCheckingResolution(0.5 / si->getMaximumExtent());  // 0.5 mm
    si->setup();
    ob::ScopedState<ob::SE2StateSpace> start(space);
    start->setXY(p.start.position.x(), p.start.position.y());
    start->setYaw(p.start.angle_rad);
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->addStartState(start);
    pdef->setGoal(std::make_shared<TargetRegion>(si, p.target.position, p.target.radius_mm));
    auto rrt = std::make_shared<og::RRT>(si);
    rrt->setGoalBias(p.settings.goal_bias);
    rrt->setProblemDefinition(pdef);
    rrt->setup();
    const auto t0 = std::chrono::steady_clock::now();
    const ob::PlannerStatus status = rrt->solve(ob::timedPlannerTerminationCondition(kTimeLimitS));
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return {status == ob::PlannerStatus::EXACT_SOLUTION, ms};
}

// One trial in a child process; a crash or abort is a failed trial at the time limit.
Trial omplTrial(const PlanningProblem& p, int seed, int* crashes) {
    int fds[2];
    if (pipe(fds) != 0) {
        return {false, kTimeLimitS * 1000.0};
    }
    std::fflush(stdout);
    const pid_t child = fork();
    if (child == 0) {
        close(fds[0]);
        const Trial t = omplTrialInThisProcess(p, seed);
        const ssize_t written = write(fds[1], &t, sizeof t);
        _exit(written == static_cast<ssize_t>(sizeof t) ? 0 : 1);
    }
    close(fds[1]);
    Trial t{false, kTimeLimitS * 1000.0};
    Trial received;
    const bool got = child > 0 && read(fds[0], &received, sizeof received) ==
                                      static_cast<ssize_t>(sizeof received);
    close(fds[0]);
    int status = 0;
    if (child > 0) {
        waitpid(child, &status, 0);
    }
    if (got && WIFEXITED(status) && WEXITSTATUS(status) == 0) {
        t = received;
    } else {
        ++*crashes;
    }
    return t;
}
#endif

// Replanning from mid-insertion tips: the planned tip at half the plan's depth, displaced
// sideways by up to +-2 mm and turned by up to +-3 degrees (what an operator click or the
// tracker reports), 100 variants; for moving-target also its events at their depth.
void benchReplanning(const Scenario& scenario) {
    PlanningProblem problem = PlanningProblem::fromScenario(scenario);
    std::vector<double> times;
    int counts[5] = {0, 0, 0, 0};
    int invalid = 0;
    for (int k = 0; k < kTrials; ++k) {
        AdaptiveReplanner replanner;
        problem.settings.seed = 1;
        const ReplanResult first =
            replanner.plan(problem, TerminationCondition::fromSettings(problem.settings));
        if (!first.reaches_target) {
            continue;
        }
        PlanningProblem mid = problem;
        const double depth = 0.5 * first.plan.lengthMm();
        const Configuration planned = first.plan.at(depth);
        const double side = -2.0 + 4.0 * (k % 10) / 9.0;
        const double turn = degToRad(-3.0 + 6.0 * (k / 10) / 9.0);
        mid.start.position = planned.position + side * Eigen::Vector2d(-std::sin(planned.angle_rad),
                                                                       std::cos(planned.angle_rad));
        mid.start.angle_rad = planned.angle_rad + turn;
        mid.start_depth_mm = depth;
        mid.settings.seed = static_cast<std::uint64_t>(k + 1);
        if (scenario.simulation) {
            for (const ScenarioEvent& e : scenario.simulation->events) {
                if (e.at_depth_mm <= depth) {
                    mid.apply(e);
                }
            }
        }
        const ReplanResult r =
            replanner.update(mid, TerminationCondition::fromSettings(mid.settings));
        times.push_back(r.time_ms);
        ++counts[static_cast<int>(r.outcome)];
        if (r.reaches_target && !validatePath(mid, r.plan, r.margin_mm).valid) {
            ++invalid;
        }
    }
    std::printf(
        "  replan %-17s median %8.4f ms  p90 %8.4f ms  adjusted %3d  replanned %3d  "
        "closest %3d  kept %3d  invalid %d\n",
        scenario.name.c_str(), percentile(times, 0.5), percentile(times, 0.9),
        counts[static_cast<int>(ReplanOutcome::adjusted)],
        counts[static_cast<int>(ReplanOutcome::replanned)],
        counts[static_cast<int>(ReplanOutcome::closest_approach)],
        counts[static_cast<int>(ReplanOutcome::kept_previous)], invalid);
}

}  // namespace

int main() {
    const std::string dir = std::string(NEEDLESTEER_SOURCE_DIR) + "/resources/scenarios/";
    const char* names[] = {"paper-single-arc", "obstacle-detour", "narrow-gap", "moving-target"};
    std::printf(
        "Arc-based RRT vs OMPL RRT (forward-only Dubins), %d trials per scenario, "
        "time limit %.1f s\n",
        kTrials, kTimeLimitS);
    std::printf("%-17s | %10s %10s %7s | %10s %10s %7s | %8s\n", "scenario", "arc med ms",
                "arc p90 ms", "arc ok", "ompl med", "ompl p90", "ompl ok", "ratio");
    std::vector<Scenario> scenarios;
    for (const char* name : names) {
        scenarios.push_back(loadScenarioFile(dir + name + ".json"));
        const PlanningProblem problem = PlanningProblem::fromScenario(scenarios.back());
        int invalid = 0;
        const Stats arc = summarise(runArcRrt(problem, &invalid));
#ifdef NEEDLESTEER_HAVE_OMPL
        std::vector<Trial> ompl_trials;
        int crashes = 0;
        for (int seed = 1; seed <= kTrials; ++seed) {
            ompl_trials.push_back(omplTrial(problem, seed, &crashes));
        }
        const Stats ompl = summarise(ompl_trials);
        std::printf("%-17s | %10.4f %10.4f %6.0f%% | %10.3f %10.3f %6.0f%% | %7.0fx%s%s\n", name,
                    arc.median, arc.p90, 100.0 * arc.success_rate, ompl.median, ompl.p90,
                    100.0 * ompl.success_rate, ompl.median / arc.median,
                    crashes > 0 ? ("  (OMPL aborts: " + std::to_string(crashes) + ")").c_str() : "",
                    invalid > 0 ? "  INVALID ARC-RRT PATHS" : "");
#else
        std::printf("%-17s | %10.4f %10.4f %6.0f%% | %10s %10s %7s | %8s%s\n", name, arc.median,
                    arc.p90, 100.0 * arc.success_rate, "-", "-", "-", "-",
                    invalid > 0 ? "  INVALID ARC-RRT PATHS" : "");
#endif
    }
#ifndef NEEDLESTEER_HAVE_OMPL
    std::printf("(OMPL not found at configure time: the comparison is skipped, not faked)\n");
#endif
    std::printf("\nAdaptive replanning from a mid-insertion tip (half depth, +-2 mm, +-3 deg):\n");
    for (const Scenario& s : scenarios) {
        benchReplanning(s);
    }
    return 0;
}
