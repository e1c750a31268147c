#include "core/scenario/session_mounting.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/scenario/scenario_loader.h"
#include "core/scenario/simulation_draw.h"

// One needle per console session: the bevel misalignment is insertion 0's for every
// insertion and for the wizard's pure insertions, the tissue drawn anew per insertion.
namespace needlesteer {
namespace {

Scenario example() {
    return loadScenarioFile(std::string(NEEDLESTEER_SOURCE_DIR) +
                            "/resources/scenarios/paper-single-arc.json");
}

bool hasLaw(const Scenario& s, const std::string& key) {
    const auto& laws = s.simulation->distributions;
    return std::any_of(laws.begin(), laws.end(),
                       [&](const KeyDistribution& d) { return d.key == key; });
}

TEST(SessionMounting, EveryInsertionHasInsertionZerosMisalignmentAndItsOwnTissue) {
    const Scenario s = example();
    ASSERT_TRUE(hasLaw(s, "tissue.misalignment.bevel_deg"));
    const std::uint64_t seed = s.simulation->seed;
    const double mounted = drawSimulation(s, seed).simulation->tissue.misalignment.bevel_deg;
    EXPECT_NE(mounted, s.simulation->tissue.misalignment.bevel_deg);  // drawn, not the centre
    for (std::uint64_t k = 0; k < 6; ++k) {
        SCOPED_TRACE(k);
        const Scenario world = drawSessionInsertion(s, k);
        const Scenario run = drawSimulation(s, seed + k);
        EXPECT_EQ(world.simulation->tissue.misalignment.bevel_deg, mounted);
        // Everything else is run k's world, as `simulate` draws it.
        EXPECT_EQ(world.simulation->seed, seed + k);
        EXPECT_EQ(world.simulation->kappa_max_true_per_mm, run.simulation->kappa_max_true_per_mm);
        EXPECT_EQ(world.simulation->initial_angle_error_deg,
                  run.simulation->initial_angle_error_deg);
        EXPECT_TRUE(world.simulation->distributions.empty());
    }
    // The tissue differs from insertion to insertion; the mounting does not.
    EXPECT_NE(drawSessionInsertion(s, 1).simulation->kappa_max_true_per_mm,
              drawSessionInsertion(s, 2).simulation->kappa_max_true_per_mm);
    EXPECT_NE(drawSimulation(s, seed + 1).simulation->tissue.misalignment.bevel_deg, mounted);
}

TEST(SessionMounting, TheWizardsWorldIsTheCentralOneWithTheSessionsNeedle) {
    const Scenario s = example();
    const Scenario mounted = sessionMounting(s);
    EXPECT_EQ(mounted.simulation->tissue.misalignment.bevel_deg,
              drawSessionInsertion(s, 3).simulation->tissue.misalignment.bevel_deg);
    EXPECT_FALSE(hasLaw(mounted, "tissue.misalignment.bevel_deg"));
    // The other laws stay, at their central values, as the wizard reads them.
    EXPECT_EQ(mounted.simulation->distributions.size(), s.simulation->distributions.size() - 1);
    EXPECT_EQ(mounted.simulation->kappa_max_true_per_mm, s.simulation->kappa_max_true_per_mm);
    EXPECT_EQ(mounted.simulation->seed, s.simulation->seed);
}

TEST(SessionMounting, AScenarioWithoutASimulationIsLeftAsItIs) {
    Scenario s = example();
    s.simulation.reset();
    EXPECT_EQ(drawSessionInsertion(s, 4), s);
    EXPECT_EQ(sessionMounting(s), s);
}

}  // namespace
}  // namespace needlesteer
