#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "core/session/session_error.h"
#include "core/session/session_files.h"
#include "tests/core/session/session_test_support.h"

namespace needlesteer {
namespace {

TEST(SessionFiles, NamesCarryTheStartTimeAndASafeScenarioName) {
    const std::string name = sessionFileName(std::time(nullptr), "paper single/arc");
    EXPECT_TRUE(
        std::regex_match(name, std::regex(R"(\d{8}-\d{6}-paper-single-arc\.nsession\.sqlite)")))
        << name;
    EXPECT_NE(sessionFileName(0, "").find("-session.nsession.sqlite"), std::string::npos);
}

TEST(SessionFiles, NewPathsNeverCollideAndListingFindsOnlySessions) {
    test::ScratchDir dir;
    const auto folder = dir / "sessions";
    const auto first = newSessionPath(folder, "a");
    ASSERT_TRUE(std::filesystem::is_directory(folder));
    std::ofstream(first).close();
    const auto second = newSessionPath(folder, "a");
    EXPECT_NE(first, second);
    std::ofstream(second).close();
    std::ofstream(folder / "notes.txt").close();
    std::ofstream(folder / (first.filename().string() + "-wal")).close();
    const auto listed = listSessionFiles(folder);
    ASSERT_EQ(listed.size(), 2U);
    EXPECT_EQ(listed[0].extension(), ".sqlite");
    EXPECT_THROW(listSessionFiles(folder / "notes.txt"), SessionError);
}

}  // namespace
}  // namespace needlesteer
