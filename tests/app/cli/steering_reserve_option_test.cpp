// `simulate --steering-reserve R`: the procedure's planning with a reserve of kappa_max in hand
// (docs/planner.md, "Steering reserve"); out-of-range and non-numeric values are refused.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/command_run.h"

namespace needlesteer {
namespace {

using nlohmann::json;
using test::runCommand;

const std::string kScenario =
    std::string(NEEDLESTEER_SOURCE_DIR) + "/resources/scenarios/paper-single-arc.json";

std::vector<std::string> openLoop(const std::vector<std::string>& extra) {
    std::vector<std::string> a = {kScenario, "--feedback", "none", "--json", "--tissue", "ideal"};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
}

TEST(SteeringReserveOption, BadValuesAreRefusedNamingTheOptionAndTheRange) {
    for (const char* bad : {"-0.1", "0.6", "1e308", "nan", "a", ""}) {
        const auto r = runCommand("simulate", openLoop({"--steering-reserve", bad}));
        EXPECT_EQ(r.status, 2) << bad;
        EXPECT_NE(r.err.find("--steering-reserve"), std::string::npos) << bad << ": " << r.err;
    }
    const auto r = runCommand("simulate", openLoop({"--steering-reserve", "0.6"}));
    EXPECT_NE(r.err.find("0.5"), std::string::npos) << r.err;  // the range is named
}

// The same run with and without a reserve: paper-single-arc's plan turns at kappa_max, so
// reserving 20 % of it gives a different plan, hence a different open-loop run; 0 is the
// default.
TEST(SteeringReserveOption, AReserveChangesThePlanAndZeroIsTheDefault) {
    const auto by_default = runCommand("simulate", openLoop({}));
    const auto zero = runCommand("simulate", openLoop({"--steering-reserve", "0"}));
    const auto reserved = runCommand("simulate", openLoop({"--steering-reserve", "0.2"}));
    ASSERT_EQ(by_default.status, 0) << by_default.err;
    ASSERT_EQ(zero.status, 0) << zero.err;
    ASSERT_EQ(reserved.status, 0) << reserved.err;
    json a = json::parse(by_default.out);
    json b = json::parse(zero.out);
    json c = json::parse(reserved.out);
    for (json* j : {&a, &b, &c}) {
        j->erase("wall_time_s");
    }
    EXPECT_EQ(a, b);
    EXPECT_NE(a["sim_time_s"], c["sim_time_s"]);
    // A slower insertion: a reserved turn has a duty cycle of at least 0.2 (eq. 3).
    EXPECT_GT(c["sim_time_s"].get<double>(), a["sim_time_s"].get<double>());
}

}  // namespace
}  // namespace needlesteer
