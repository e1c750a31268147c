#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "core/scenario/scenario_loader.h"
#include "sim/closed_loop_simulation.h"

// `simulate` renders and rectifies only the tracker's region of interest of each frame. The
// pixels there are the whole frame's, so a run that renders whole frames is the same run,
// number for number: the speed costs nothing in what the tracker sees.
namespace needlesteer::sim {
namespace {

TEST(RegionRendering, ARunRenderingOnlyTheTrackersRegionIsTheRunRenderingWholeFrames) {
    Scenario s = loadScenarioFile(std::string(NEEDLESTEER_SOURCE_DIR) +
                                  "/resources/scenarios/paper-single-arc.json");
    // Every effect on (the default world), the target 65 mm deep and 2 mm to the side: a
    // short insertion, with room to correct the entry's error either way.
    s.target.position = {42.0, 70.0};
    SimulationOptions o;
    o.feedback = FeedbackMode::Tracking;
    o.seed = 2;
    o.keep_traces = true;
    const SimulationResult region = simulateInsertion(s, o);
    o.whole_frames = true;
    const SimulationResult whole = simulateInsertion(s, o);
    ASSERT_TRUE(region.planned);
    EXPECT_EQ(region.end_reason, "plan_complete");
    EXPECT_GT(region.frames, 300);
    EXPECT_LT(region.final_error_mm, 1.0);
    EXPECT_EQ(region.frames, whole.frames);
    EXPECT_EQ(region.updates, whole.updates);
    EXPECT_EQ(region.final_error_mm, whole.final_error_mm);
    EXPECT_EQ(region.curvature_ratio, whole.curvature_ratio);
    EXPECT_EQ(region.plans, whole.plans);
    EXPECT_EQ(region.sim_time_s, whole.sim_time_s);
    ASSERT_EQ(region.trace.size(), whole.trace.size());
    for (std::size_t i = 0; i < region.trace.size(); ++i) {
        EXPECT_EQ(region.trace[i].true_tip, whole.trace[i].true_tip) << i;
        EXPECT_EQ(region.trace[i].deviation_mm, whole.trace[i].deviation_mm) << i;
    }
    // The whole frames cost more of the wall clock; printed, not asserted.
    std::printf("wall: %.2f s rendering the region, %.2f s rendering whole frames\n",
                region.wall_time_s, whole.wall_time_s);
}

}  // namespace
}  // namespace needlesteer::sim
