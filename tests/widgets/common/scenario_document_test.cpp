#include <limits>

#include <gtest/gtest.h>
#include <QSignalSpy>

#include "tests/support/sample_scenario.h"
#include "widgets/common/scenario_document.h"

namespace needlesteer::widgets {
namespace {

using test::sameScenario;
using test::sampleScenario;

TEST(ScenarioDocument, UndoAndRedoRestoreEveryKindOfEdit) {
    ScenarioDocument doc;
    doc.reset(sampleScenario(), QString());
    std::vector<Scenario> states{doc.scenario()};

    ASSERT_TRUE(doc.setWorkspace(Workspace::rect(-5, 0, 110, 160)));
    states.push_back(doc.scenario());
    ASSERT_TRUE(
        doc.setWorkspace(Workspace{false, Polygon{{{0, 0}, {120, 0}, {100, 160}, {0, 150}}}}));
    states.push_back(doc.scenario());
    ASSERT_TRUE(doc.addObstacle({"", Circle{{30, 40}, 5}}));
    states.push_back(doc.scenario());
    ASSERT_TRUE(doc.addObstacle({"bone", Polygon{{{60, 90}, {80, 90}, {70, 100}}}}));
    states.push_back(doc.scenario());
    ASSERT_TRUE(doc.replaceObstacle(0, {"vessel", Circle{{52, 71}, 9}}, "Move"));
    states.push_back(doc.scenario());
    ASSERT_TRUE(doc.removeObstacle(1));
    states.push_back(doc.scenario());
    ASSERT_TRUE(doc.setEntry({{42, 4}, degToRad(80)}, "Set entry point"));
    states.push_back(doc.scenario());
    ASSERT_TRUE(doc.setTarget({{65, 120}, 2.5}, "Set target"));
    states.push_back(doc.scenario());
    ASSERT_TRUE(doc.setSafetyMargin(2.0));
    states.push_back(doc.scenario());

    ASSERT_EQ(doc.undoStack()->count(), 9);
    EXPECT_EQ(doc.scenario().obstacles.size(), 2u);
    EXPECT_EQ(doc.scenario().obstacles[1].id, "bone");

    for (int i = static_cast<int>(states.size()) - 2; i >= 0; --i) {
        doc.undoStack()->undo();
        EXPECT_TRUE(sameScenario(doc.scenario(), states[static_cast<std::size_t>(i)]))
            << "after undoing to state " << i;
    }
    EXPECT_FALSE(doc.isModified());
    for (std::size_t i = 1; i < states.size(); ++i) {
        doc.undoStack()->redo();
        EXPECT_TRUE(sameScenario(doc.scenario(), states[i])) << "after redoing to state " << i;
    }
    EXPECT_TRUE(doc.isModified());
}

TEST(ScenarioDocument, EveryChangeIsSignalledWithThePartItTouched) {
    ScenarioDocument doc;
    doc.reset(sampleScenario(), QString());
    QSignalSpy spy(&doc, &ScenarioDocument::changed);
    doc.setTarget({{61, 125}, 1.0}, "Move target");
    doc.undoStack()->undo();
    doc.addObstacle({"", Circle{{20, 20}, 3}});
    ASSERT_EQ(spy.count(), 3);
    EXPECT_EQ(spy[0][0].value<ScenarioPart>(), ScenarioPart::Target);
    EXPECT_EQ(spy[1][0].value<ScenarioPart>(), ScenarioPart::Target);
    EXPECT_EQ(spy[2][0].value<ScenarioPart>(), ScenarioPart::Obstacles);
}

TEST(ScenarioDocument, DegenerateEditsAreRefusedWithAReasonAndChangeNothing) {
    ScenarioDocument doc;
    doc.reset(sampleScenario(), QString());
    const Scenario before = doc.scenario();
    const double nan = std::numeric_limits<double>::quiet_NaN();

    EXPECT_FALSE(doc.addObstacle({"", Polygon{{{0, 0}, {10, 0}}}}));
    EXPECT_TRUE(doc.lastError().contains("at least 3 vertices")) << doc.lastError().toStdString();
    EXPECT_FALSE(doc.addObstacle({"", Polygon{{{0, 0}, {10, 10}, {10, 0}, {0, 10}}}}));
    EXPECT_TRUE(doc.lastError().contains("self-intersecting")) << doc.lastError().toStdString();
    EXPECT_FALSE(doc.addObstacle({"", Polygon{{{0, 0}, {5, 5}, {10, 10}}}}));
    EXPECT_TRUE(doc.lastError().contains("folds back"));
    EXPECT_FALSE(doc.addObstacle({"", Circle{{10, 10}, 0.0}}));
    EXPECT_TRUE(doc.lastError().contains("radius above 0"));
    EXPECT_FALSE(doc.addObstacle({"vessel", Circle{{10, 10}, 2.0}}));
    EXPECT_TRUE(doc.lastError().contains("already used"));
    EXPECT_FALSE(doc.setWorkspace(Workspace{false, Polygon{{{0, 0}, {nan, 0}, {5, 5}}}}));
    EXPECT_FALSE(doc.setTarget({{10, 10}, -1.0}, "Set target"));
    EXPECT_FALSE(doc.setEntry({{nan, 1}, 0.0}, "Set entry point"));
    EXPECT_FALSE(doc.replaceObstacle(3, {"x", Circle{{1, 1}, 1}}, "Move"));
    EXPECT_FALSE(doc.removeObstacle(-1));
    EXPECT_FALSE(doc.setSafetyMargin(-0.5));

    EXPECT_EQ(doc.undoStack()->count(), 0);
    EXPECT_TRUE(sameScenario(doc.scenario(), before));
}

TEST(ScenarioDocument, AnEditThatChangesNothingPushesNothing) {
    ScenarioDocument doc;
    doc.reset(sampleScenario(), QString());
    EXPECT_TRUE(doc.setTarget(doc.scenario().target, "Move target"));
    EXPECT_TRUE(doc.replaceObstacle(0, doc.scenario().obstacles[0], "Move"));
    EXPECT_EQ(doc.undoStack()->count(), 0);
}

TEST(ScenarioDocument, NudgesOfOneItemMergeIntoOneUndoStep) {
    ScenarioDocument doc;
    doc.reset(sampleScenario(), QString());
    for (int i = 1; i <= 4; ++i) {
        ASSERT_TRUE(doc.replaceObstacle(0, {"vessel", Circle{{50.0 + 0.5 * i, 70}, 8}}, "Move", 0));
    }
    EXPECT_EQ(doc.undoStack()->count(), 1);
    ASSERT_TRUE(doc.setTarget({{60.5, 125}, 1.0}, "Move target", 9000));
    EXPECT_EQ(doc.undoStack()->count(), 2);
    doc.undoStack()->undo();
    doc.undoStack()->undo();
    EXPECT_EQ(std::get<Circle>(doc.scenario().obstacles[0].shape).center.x(), 50.0);
}

TEST(ScenarioDocument, ResetClearsHistoryAndSavingMarksClean) {
    ScenarioDocument doc;
    doc.reset(sampleScenario(), QString());
    doc.setSafetyMargin(3.0);
    EXPECT_TRUE(doc.isModified());
    doc.markSaved("/tmp/a.json");
    EXPECT_FALSE(doc.isModified());
    EXPECT_EQ(doc.filePath(), "/tmp/a.json");
    doc.setSafetyMargin(4.0);
    doc.reset(sampleScenario(), "/tmp/b.json");
    EXPECT_EQ(doc.undoStack()->count(), 0);
    EXPECT_FALSE(doc.isModified());
    EXPECT_EQ(doc.scenario().safety_margin_mm, 1.0);
}

TEST(ScenarioDocument, FreshObstacleIdsAreUnique) {
    ScenarioDocument doc;
    Scenario s = sampleScenario();
    s.obstacles.push_back({"obstacle-2", Circle{{10, 10}, 1}});
    doc.reset(s, QString());
    const std::string id = doc.freshObstacleId();
    EXPECT_EQ(doc.obstacleIndex(id), -1);
    ASSERT_TRUE(doc.addObstacle({"", Circle{{20, 20}, 1}}));
    EXPECT_EQ(doc.scenario().obstacles.back().id, id);
    EXPECT_NE(doc.freshObstacleId(), id);
}

}  // namespace
}  // namespace needlesteer::widgets
