// The polygon tools (polygon_tool.h): workspace polygon and polygon obstacle share the
// click-by-click gesture. Driven without a view (click_tool_fixture.h: 4 px per mm, exact).
#include "tests/widgets/view/click_tool_fixture.h"

namespace needlesteer::widgets {
namespace {

using PolygonToolTest = test::ClickToolTest;

TEST_F(PolygonToolTest, ClickingTheFirstCornerAgainClosesTheObstacle) {
    use(PlaneTool::PolygonObstacle);
    EXPECT_EQ(click(px(10, 30)), "first corner");
    EXPECT_EQ(click(px(30, 30)), "add corner");
    click(px(20, 45));
    EXPECT_TRUE(tool->inProgress());
    EXPECT_EQ(s().obstacles.size(), 1u);  // nothing added before it is closed
    click(px(11, 31));                    // 5.7 px from the first corner: within the 9 px grab
    ASSERT_EQ(s().obstacles.size(), 2u);
    const auto& p = std::get<Polygon>(s().obstacles[1].shape);
    ASSERT_EQ(p.vertices.size(), 3u);
    EXPECT_EQ(p.vertices[0], Eigen::Vector2d(10, 30));
    EXPECT_EQ(p.vertices[1], Eigen::Vector2d(30, 30));
    EXPECT_EQ(p.vertices[2], Eigen::Vector2d(20, 45));
    EXPECT_EQ(s().obstacles[1].id, "obstacle-2");
    EXPECT_EQ(undoSteps(), 1);
    EXPECT_FALSE(tool->inProgress());
    EXPECT_TRUE(tool->gesture().polygon.empty());
}

TEST_F(PolygonToolTest, TheGestureShowsTheCornersAndTheRubberBandToTheCursor) {
    use(PlaneTool::PolygonObstacle);
    tool->move(px(5, 5));
    EXPECT_FALSE(tool->gesture().rubber_to.has_value());  // nothing to stretch yet
    click(px(10, 30));
    click(px(30, 30));
    tool->move(px(22, 47));
    const GesturePreview g = tool->gesture();
    ASSERT_EQ(g.polygon.size(), 2u);
    EXPECT_EQ(g.polygon[1], Eigen::Vector2d(30, 30));
    ASSERT_TRUE(g.rubber_to.has_value());
    EXPECT_EQ(*g.rubber_to, Eigen::Vector2d(22, 47));
    EXPECT_FALSE(tool->dragging());  // corners are clicks, not a drag
    EXPECT_EQ(tool->preview(), nullptr);
}

TEST_F(PolygonToolTest, BackspaceTakesBackACornerAndEnterClosesTheWorkspace) {
    use(PlaneTool::WorkspacePolygon);
    click(px(0, 0));
    click(px(100, 0));
    click(px(55, 55));  // a wrong corner
    tool->key(Qt::Key_Backspace, Qt::NoModifier);
    click(px(100, 150));
    click(px(0, 150));
    tool->key(Qt::Key_Return, Qt::NoModifier);
    const Workspace& w = s().workspace;
    EXPECT_FALSE(w.is_rect);
    ASSERT_EQ(w.polygon.vertices.size(), 4u);
    EXPECT_EQ(w.polygon.vertices[2], Eigen::Vector2d(100, 150));
    EXPECT_EQ(w.polygon.vertices[3], Eigen::Vector2d(0, 150));
    EXPECT_EQ(lastUndoText(), "Draw workspace polygon");
}

TEST_F(PolygonToolTest, TwoCornersAreRefusedAndKept) {
    use(PlaneTool::PolygonObstacle);
    click(px(10, 30));
    click(px(30, 30));
    tool->key(Qt::Key_Enter, Qt::NoModifier);
    EXPECT_EQ(s().obstacles.size(), 1u);
    EXPECT_TRUE(lastRefusal().contains("at least 3 corners; it has 2"))
        << lastRefusal().toStdString();
    EXPECT_EQ(tool->gesture().polygon.size(), 2u);
}

TEST_F(PolygonToolTest, ASelfCrossingPolygonIsRefusedAndKeptForFixing) {
    use(PlaneTool::PolygonObstacle);
    click(px(10, 30));
    click(px(30, 50));
    click(px(30, 30));
    click(px(10, 50));
    tool->key(Qt::Key_Return, Qt::NoModifier);
    EXPECT_EQ(s().obstacles.size(), 1u);
    ASSERT_EQ(refused->count(), 1);
    EXPECT_TRUE(lastRefusal().contains("self-intersecting")) << lastRefusal().toStdString();
    EXPECT_EQ(tool->gesture().polygon.size(), 4u);
    // Taking back the last two corners and placing the third right fixes it.
    tool->key(Qt::Key_Backspace, Qt::NoModifier);
    tool->key(Qt::Key_Backspace, Qt::NoModifier);
    click(px(10, 50));
    tool->key(Qt::Key_Return, Qt::NoModifier);
    ASSERT_EQ(s().obstacles.size(), 2u);
    const auto& v = std::get<Polygon>(s().obstacles[1].shape).vertices;
    ASSERT_EQ(v.size(), 3u);
    EXPECT_EQ(v[1], Eigen::Vector2d(30, 50));
    EXPECT_EQ(v[2], Eigen::Vector2d(10, 50));
}

TEST_F(PolygonToolTest, ADoubleClickClosesAndItsSecondPressAddsNoCorner) {
    use(PlaneTool::PolygonObstacle);
    click(px(10, 30));
    click(px(30, 30));
    click(px(20, 45));
    click(px(20.25, 45.25));  // a second press 1.4 px away: the same corner
    EXPECT_EQ(tool->gesture().polygon.size(), 3u);
    EXPECT_TRUE(tool->doubleClick(px(20, 45)));
    ASSERT_EQ(s().obstacles.size(), 2u);
    EXPECT_EQ(std::get<Polygon>(s().obstacles[1].shape).vertices.size(), 3u);
}

TEST_F(PolygonToolTest, ARightPressClosesThePolygon) {
    use(PlaneTool::WorkspacePolygon);
    click(px(0, 0));
    click(px(90, 0));
    click(px(45, 140));
    EXPECT_TRUE(tool->rightPress());  // the view does not cancel: the tool used it
    EXPECT_EQ(s().workspace.polygon.vertices.size(), 3u);
    EXPECT_EQ(s().workspace.polygon.vertices[2], Eigen::Vector2d(45, 140));
}

TEST_F(PolygonToolTest, CancelDropsTheCorners) {
    use(PlaneTool::PolygonObstacle);
    click(px(10, 30));
    click(px(30, 30));
    tool->cancel();
    EXPECT_FALSE(tool->inProgress());
    EXPECT_TRUE(tool->gesture().polygon.empty());
    EXPECT_FALSE(tool->gesture().rubber_to.has_value());
    EXPECT_EQ(click(px(50, 30)), "first corner");
    EXPECT_EQ(undoSteps(), 0);
}

TEST_F(PolygonToolTest, SnappedCornersLieOnTheGrid) {
    context.snapping = {true, 5.0};
    use(PlaneTool::PolygonObstacle);
    click(px(9, 31));
    click(px(31, 29));
    click(px(19, 46));
    tool->key(Qt::Key_Return, Qt::NoModifier);
    ASSERT_EQ(s().obstacles.size(), 2u);
    const auto& v = std::get<Polygon>(s().obstacles[1].shape).vertices;
    EXPECT_EQ(v[0], Eigen::Vector2d(10, 30));
    EXPECT_EQ(v[1], Eigen::Vector2d(30, 30));
    EXPECT_EQ(v[2], Eigen::Vector2d(20, 45));
}

}  // namespace
}  // namespace needlesteer::widgets
