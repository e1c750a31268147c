#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/scenario/scenario_loader.h"
#include "sim/closed_loop_simulation.h"

// `simulate --align-bevel`: the bevel alignment on the run's own simulated camera before the
// insertion, its correction configured; the default runs no alignment at all.
namespace needlesteer::sim {
namespace {

Scenario misaligned(double bevel_deg) {
    Scenario s = loadScenarioFile(std::string(NEEDLESTEER_SOURCE_DIR) +
                                  "/resources/scenarios/paper-single-arc.json");
    s.simulation->distributions.clear();  // this misalignment, not a drawn one
    s.simulation->tissue.misalignment.bevel_deg = bevel_deg;
    return s;
}

TEST(AlignBevelSimulation, TheCorrectionBringsTheOpenLoopInsertionBackInThePlane) {
    const Scenario s = misaligned(6.0);
    SimulationOptions plain;
    plain.feedback = FeedbackMode::None;
    const SimulationResult before = simulateInsertion(s, plain);
    EXPECT_FALSE(before.bevel_correction_deg.has_value());  // the default: no alignment
    SimulationOptions aligned = plain;
    aligned.align_bevel = true;
    const SimulationResult after = simulateInsertion(s, aligned);
    ASSERT_TRUE(after.bevel_correction_deg.has_value());
    EXPECT_TRUE(after.bevel_alignment_refused.empty()) << after.bevel_alignment_refused;
    std::printf("correction %.2f deg (truth -6); out of plane %.2f mm -> %.2f mm\n",
                *after.bevel_correction_deg, before.out_of_plane_mm, after.out_of_plane_mm);
    EXPECT_NEAR(*after.bevel_correction_deg, -6.0, 1.0);
    EXPECT_GT(std::abs(before.out_of_plane_mm), 1.0);
    EXPECT_LT(std::abs(after.out_of_plane_mm), std::abs(before.out_of_plane_mm) / 3.0);
}

}  // namespace
}  // namespace needlesteer::sim
