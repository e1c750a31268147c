// The Select tool (select_tool.h) and what its presses grab (plane_hit.h), driven without a
// view (click_tool_fixture.h: 4 px per mm, exact). The sample scenario: a circle obstacle
// of radius 8 mm at (50, 70), the entry at (40, 5) pointing down, the target at (60, 125).
#include <cmath>

#include "core/common/angles.h"
#include "tests/widgets/view/click_tool_fixture.h"
#include "widgets/view/plane_hit.h"

namespace needlesteer::widgets {
namespace {

using Kind = PlaneHit::Kind;

class SelectToolTest : public test::ClickToolTest {
  protected:
    SelectToolTest() { use(PlaneTool::Select); }
    PlaneHit hit(double x_mm, double y_mm) const {
        return hitTest(s(), transform, context.entry_locked, px(x_mm, y_mm));
    }
};

TEST_F(SelectToolTest, DraggingAnObstacleMovesItByTheDragInOneUndoStep) {
    EXPECT_EQ(drag(px(50, 70), px(60, 85)), "move obstacle");
    const auto& c = std::get<Circle>(s().obstacles[0].shape);
    EXPECT_EQ(c.center, Eigen::Vector2d(60, 85));
    EXPECT_EQ(c.radius, 8.0);
    EXPECT_EQ(context.selection.kind, PlaneSelection::Kind::Obstacle);
    EXPECT_EQ(context.selection.index, 0);
    EXPECT_EQ(undoSteps(), 1);
    EXPECT_EQ(lastUndoText(), "Move obstacle 'vessel'");
}

TEST_F(SelectToolTest, TheMovePreviewsUntilTheRelease) {
    tool->press(px(50, 70));
    tool->move(px(55, 72));
    ASSERT_NE(tool->preview(), nullptr);
    EXPECT_EQ(std::get<Circle>(tool->preview()->obstacles[0].shape).center,
              Eigen::Vector2d(55, 72));
    EXPECT_EQ(std::get<Circle>(s().obstacles[0].shape).center, Eigen::Vector2d(50, 70));
    tool->cancel();
    EXPECT_EQ(tool->preview(), nullptr);
    EXPECT_EQ(undoSteps(), 0);
}

TEST_F(SelectToolTest, DraggingACircleRimResizesIt) {
    EXPECT_EQ(drag(px(58, 70), px(62, 70)), "resize obstacle");  // the rim is 32 px out
    EXPECT_DOUBLE_EQ(std::get<Circle>(s().obstacles[0].shape).radius, 12.0);
    EXPECT_EQ(lastUndoText(), "Resize obstacle 'vessel'");
}

TEST_F(SelectToolTest, DraggingAPolygonCornerReshapesIt) {
    ASSERT_TRUE(doc.addObstacle({"", Polygon{{{10, 30}, {30, 30}, {20, 45}}}}));
    EXPECT_EQ(drag(px(30, 30), px(35, 32)), "move obstacle corner");
    const auto& v = std::get<Polygon>(s().obstacles[1].shape).vertices;
    EXPECT_EQ(v[1], Eigen::Vector2d(35, 32));
    EXPECT_EQ(v[0], Eigen::Vector2d(10, 30));
    EXPECT_EQ(lastUndoText(), "Reshape obstacle 'obstacle-2'");
}

TEST_F(SelectToolTest, DraggingTheEntryArrowTurnsItAndKeepsItsPoint) {
    // The handle sits kEntryHandlePx (46 px) along the heading, straight down.
    const QPointF handle = px(40, 5) + QPointF(0, kEntryHandlePx);
    EXPECT_EQ(drag(handle, px(50, 15)), "turn entry");
    EXPECT_DOUBLE_EQ(s().entry.angle_rad, std::atan2(10.0, 10.0));
    EXPECT_EQ(s().entry.position, Eigen::Vector2d(40, 5));
    EXPECT_EQ(lastUndoText(), "Turn entry angle");
}

TEST_F(SelectToolTest, ALockedEntryIsNotGrabbedAndThePressPansInstead) {
    context.entry_locked = true;
    EXPECT_EQ(hit(40, 5).kind, Kind::None);
    EXPECT_EQ(drag(px(40, 5), px(45, 5)), "pan");
    EXPECT_EQ(s().entry.position, Eigen::Vector2d(40, 5));
    EXPECT_EQ(undoSteps(), 0);
}

TEST_F(SelectToolTest, DraggingAWorkspaceCornerKeepsTheRectangle) {
    EXPECT_EQ(drag(px(100, 150), px(90, 140)), "move workspace corner");
    const Workspace& w = s().workspace;
    EXPECT_TRUE(w.is_rect);
    EXPECT_EQ(w.polygon.vertices[0], Eigen::Vector2d(0, 0));
    EXPECT_EQ(w.polygon.vertices[2], Eigen::Vector2d(90, 140));
}

TEST_F(SelectToolTest, AClickSelectsAndEditsNothing) {
    click(px(60, 125));
    EXPECT_EQ(context.selection.kind, PlaneSelection::Kind::Target);
    click(px(51, 71));
    EXPECT_EQ(context.selection.kind, PlaneSelection::Kind::Obstacle);
    click(px(20, 100));  // empty space
    EXPECT_EQ(context.selection.kind, PlaneSelection::Kind::None);
    EXPECT_EQ(undoSteps(), 0);
}

TEST_F(SelectToolTest, ArrowKeysNudgeTheSelectionInOneUndoStep) {
    click(px(60, 125));
    for (int i = 0; i < 4; ++i) {
        tool->key(Qt::Key_Right, Qt::NoModifier);  // 0.5 mm
    }
    tool->key(Qt::Key_Down, Qt::ShiftModifier);  // 5 mm
    EXPECT_EQ(s().target.position, Eigen::Vector2d(62, 130));
    EXPECT_EQ(undoSteps(), 1);
}

TEST_F(SelectToolTest, DeleteRemovesTheSelectedObstacleAndTheSelection) {
    click(px(50, 70));
    tool->key(Qt::Key_Delete, Qt::NoModifier);
    EXPECT_TRUE(s().obstacles.empty());
    EXPECT_EQ(context.selection.kind, PlaneSelection::Kind::None);
    EXPECT_EQ(lastUndoText(), "Delete obstacle 'vessel'");
    tool->key(Qt::Key_Delete, Qt::NoModifier);  // nothing selected: nothing happens
    EXPECT_EQ(undoSteps(), 1);
}

TEST_F(SelectToolTest, DraggingEmptySpacePansWithAClosedHand) {
    const QPointF offset = transform.offset();
    EXPECT_EQ(tool->press(px(20, 100)), "pan");
    EXPECT_EQ(tool->cursor().shape(), Qt::ClosedHandCursor);
    tool->move(px(25, 103));
    tool->release(px(30, 110));
    EXPECT_EQ(transform.offset() - offset, QPointF(40, 40));
    EXPECT_EQ(tool->cursor().shape(), Qt::ArrowCursor);
    EXPECT_EQ(undoSteps(), 0);
}

TEST_F(SelectToolTest, TheHoverCursorTellsWhatAPressWouldGrab) {
    const auto hover = [this](double x, double y) {
        tool->move(px(x, y));
        return tool->cursor().shape();
    };
    EXPECT_EQ(hover(50, 70), Qt::SizeAllCursor);       // obstacle
    EXPECT_EQ(hover(58, 70), Qt::SizeFDiagCursor);     // its rim
    EXPECT_EQ(hover(40, 5), Qt::SizeAllCursor);        // entry point
    EXPECT_EQ(hover(40, 16.5), Qt::CrossCursor);       // entry arrow
    EXPECT_EQ(hover(100, 0), Qt::PointingHandCursor);  // workspace corner
    EXPECT_EQ(hover(20, 100), Qt::ArrowCursor);        // nothing
    hover(50, 70);
    tool->cancel();  // the view left the tool: back to the arrow until the next move
    EXPECT_EQ(tool->cursor().shape(), Qt::ArrowCursor);
}

TEST_F(SelectToolTest, AnUndoThatTakesTheGrabbedObstacleAwayEndsTheDrag) {
    ASSERT_TRUE(doc.addObstacle({"", Circle{{20, 100}, 5.0}}));
    tool->press(px(20, 100));
    tool->move(px(25, 100));
    doc.undoStack()->undo();  // the obstacle being dragged is gone
    EXPECT_FALSE(tool->inProgress());
    tool->move(px(30, 100));
    tool->release(px(30, 100));
    EXPECT_EQ(s().obstacles.size(), 1u);
    EXPECT_EQ(undoSteps(), 1);  // only the undone add
}

TEST(PlaneHitTest, TheLastDrawnObstacleAndTheTargetRimComeFirst) {
    Scenario s = needlesteer::test::sampleScenario();
    s.obstacles.push_back({"over", Circle{{55.0, 70.0}, 8.0}});
    s.target.radius_mm = 5.0;  // 20 px: its rim is grabbable
    ViewTransform t;
    t.fit(QRectF(0, 0, 200, 150), QSizeF(800, 600), 0.0);  // 4 px per mm
    const auto at = [&](double x, double y) { return hitTest(s, t, false, {4 * x, 4 * y}); };
    EXPECT_EQ(at(52, 70).kind, Kind::MoveObstacle);
    EXPECT_EQ(at(52, 70).index, 1);  // both hold it: the one drawn last, on top
    EXPECT_EQ(at(44, 70).index, 0);
    EXPECT_EQ(at(65, 125).kind, Kind::ResizeTarget);
    EXPECT_EQ(at(61, 125).kind, Kind::MoveTarget);
    EXPECT_EQ(at(100, 150).kind, Kind::MoveWorkspaceVertex);
    EXPECT_EQ(at(100, 150).vertex, 2);
    EXPECT_EQ(at(20, 20).kind, Kind::None);
}

}  // namespace
}  // namespace needlesteer::widgets
