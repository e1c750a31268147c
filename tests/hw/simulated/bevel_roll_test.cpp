#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/common/angles.h"
#include "hw/config/rig_config.h"
#include "hw/simulated/simulated_rig_factory.h"
#include "tests/support/rig_harness.h"

// The rig's needle.bevel_roll_deg through the steering configuration to joint 6 and the
// simulated tissue: the effective misalignment is the tissue's bevel_deg plus the roll, so
// storing the bevel alignment's correction (-bevel_deg) brings the needle back in the plane.
namespace needlesteer {
namespace {

using testing_support::makeSchedule;
using testing_support::RigHarness;

// paper-single-arc without noise or entry errors, its tissue ideal but for a misaligned bevel
// (and, with `all`, every other effect).
Scenario misaligned(double bevel_deg, bool all = false) {
    Scenario s = testing_support::paperScenario();
    s.simulation->initial_angle_error_deg = 0.0;
    s.simulation->initial_position_error_mm = {0.0, 0.0};
    s.simulation->curvature_noise = 0.0;
    s.simulation->tissue = all ? TissueEffects{} : TissueEffects::ideal();
    s.simulation->tissue.misalignment.on = true;
    s.simulation->tissue.misalignment.bevel_deg = bevel_deg;
    return s;
}

// A pure insertion (DC = 0) to 80 mm with the rig configured with `roll_deg`; the true tip's
// distance from the plane at the end.
double outOfPlaneAfterPureInsertion(const Scenario& s, double roll_deg, double* depth = nullptr) {
    RigConfig config;
    config.needle.bevel_roll_deg = roll_deg;
    const SteeringConfig steering = steeringConfigFor(SimulatedRig(s), s, config);
    EXPECT_DOUBLE_EQ(steering.duty_cycle.bevel_roll_rad, degToRad(roll_deg));
    RigHarness h(s, {}, nullptr, &steering);
    h.keep_samples = false;
    h.start(makeSchedule({{0.0, 80.0, 0.0, 1}}));
    h.runToCompletion(200.0);
    EXPECT_EQ(h.cycle.faults(), 0U);
    EXPECT_TRUE(h.cycle.insertionComplete());
    if (depth != nullptr) {
        *depth = h.rig.truth().arc_length_mm;
    }
    return h.rig.truth().out_of_plane_mm;
}

// The tilted arc's out-of-plane part at arc length s: (1 - cos(kappa s)) / kappa sin m.
double closedForm(double kappa, double s, double m_deg) {
    return (1.0 - std::cos(kappa * s)) / kappa * std::sin(degToRad(m_deg));
}

TEST(BevelRoll, TheRollAddsToTheTissuesMisalignment) {
    const Scenario s = misaligned(4.0);
    const double kappa = s.simulation->kappa_max_true_per_mm;
    double arc = 0.0;
    const double none = outOfPlaneAfterPureInsertion(s, 0.0, &arc);
    const double doubled = outOfPlaneAfterPureInsertion(s, 4.0);
    std::printf("out of plane at %.2f mm: roll 0 %.3f mm, roll +4 deg %.3f mm\n", arc, none,
                doubled);
    EXPECT_NEAR(std::abs(none), std::abs(closedForm(kappa, arc, 4.0)),
                0.03 * std::abs(closedForm(kappa, arc, 4.0)));
    EXPECT_NEAR(std::abs(doubled), std::abs(closedForm(kappa, arc, 8.0)),
                0.03 * std::abs(closedForm(kappa, arc, 8.0)));
    EXPECT_GT(none * doubled, 0.0);  // the same side, twice as far
}

TEST(BevelRoll, StoringTheCorrectionBringsThePureInsertionBackInThePlane) {
    // Ideal tissue but the misalignment: 4 deg off, then the correction -4 deg stored.
    const Scenario s = misaligned(4.0);
    const double before = outOfPlaneAfterPureInsertion(s, 0.0);
    const double after = outOfPlaneAfterPureInsertion(s, -4.0);
    std::printf("out of plane: %.3f mm misaligned, %.4f mm corrected\n", before, after);
    EXPECT_GT(std::abs(before), 0.6);  // about 0.75 mm at 80 mm
    EXPECT_LT(std::abs(after), std::abs(before) / 50.0);
    // A correction off by 1 deg (what the alignment guarantees) leaves a quarter of it.
    EXPECT_LT(std::abs(outOfPlaneAfterPureInsertion(s, -3.0)), 0.3 * std::abs(before));
}

TEST(BevelRoll, TheCorrectionHoldsWithEveryTissueEffectOn) {
    // Torsion, slip and the stiffer surface layer too: the roll is turned at the entry, where
    // the shaft has no tissue to lag against.
    const Scenario s = misaligned(-6.0, true);
    const double before = outOfPlaneAfterPureInsertion(s, 0.0);
    const double after = outOfPlaneAfterPureInsertion(s, 6.0);
    std::printf("every effect: %.3f mm misaligned, %.4f mm corrected\n", before, after);
    EXPECT_GT(std::abs(before), 0.8);
    EXPECT_LT(std::abs(after), std::abs(before) / 20.0);
}

}  // namespace
}  // namespace needlesteer
