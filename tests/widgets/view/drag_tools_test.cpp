// The tools that draw with one drag: workspace rectangle, circle obstacle, entry, target,
// tip correction and pan (drag_tool.h), driven without a view (click_tool_fixture.h: 4 px
// per mm, exact).
#include <cmath>

#include "core/common/angles.h"
#include "tests/widgets/view/click_tool_fixture.h"

namespace needlesteer::widgets {
namespace {

using DragToolTest = test::ClickToolTest;

TEST_F(DragToolTest, ARectangleDragDrawsTheWorkspaceFromCornerToCorner) {
    use(PlaneTool::WorkspaceRect);
    const QString action = drag(px(10, 20), px(40, 60));
    EXPECT_EQ(action, "press");
    const Workspace& w = s().workspace;
    EXPECT_TRUE(w.is_rect);
    ASSERT_EQ(w.polygon.vertices.size(), 4u);
    EXPECT_EQ(w.polygon.vertices[0], Eigen::Vector2d(10, 20));
    EXPECT_EQ(w.polygon.vertices[2], Eigen::Vector2d(40, 60));
    EXPECT_EQ(undoSteps(), 1);
    EXPECT_EQ(lastUndoText(), "Draw workspace rectangle");
    EXPECT_FALSE(tool->inProgress());
    EXPECT_EQ(tool->preview(), nullptr);
}

TEST_F(DragToolTest, TheRectanglePreviewFollowsTheDragAndTheDocumentWaitsForTheRelease) {
    use(PlaneTool::WorkspaceRect);
    tool->press(px(40, 60));
    tool->move(px(25, 40));  // dragged up and left: the corners sort themselves
    ASSERT_TRUE(tool->inProgress());
    ASSERT_NE(tool->preview(), nullptr);
    EXPECT_EQ(tool->preview()->workspace.polygon.vertices[0], Eigen::Vector2d(25, 40));
    EXPECT_EQ(tool->preview()->workspace.polygon.vertices[2], Eigen::Vector2d(40, 60));
    EXPECT_EQ(s().workspace.polygon.vertices[2], Eigen::Vector2d(100, 150));  // unchanged
    EXPECT_EQ(undoSteps(), 0);
    tool->release(px(10, 20));
    EXPECT_EQ(s().workspace.polygon.vertices[0], Eigen::Vector2d(10, 20));
    EXPECT_EQ(s().workspace.polygon.vertices[2], Eigen::Vector2d(40, 60));
}

TEST_F(DragToolTest, ARectangleUnder2MmOrAClickIsRefusedWithTheReason) {
    use(PlaneTool::WorkspaceRect);
    click(px(10, 20));
    drag(px(10, 20), px(40, 21.5));  // 30 x 1.5 mm
    EXPECT_EQ(undoSteps(), 0);
    ASSERT_EQ(refused->count(), 2);
    EXPECT_TRUE(lastRefusal().contains("at least 2 mm each way")) << lastRefusal().toStdString();
}

TEST_F(DragToolTest, SnappingPutsTheCornersOnTheGrid) {
    context.snapping = {true, 5.0};
    use(PlaneTool::WorkspaceRect);
    drag(px(9.4, 21.1), px(38.6, 61.7));
    EXPECT_EQ(s().workspace.polygon.vertices[0], Eigen::Vector2d(10, 20));
    EXPECT_EQ(s().workspace.polygon.vertices[2], Eigen::Vector2d(40, 60));
}

TEST_F(DragToolTest, ACircleIsCentredAtThePressWithTheDragAsItsRadius) {
    use(PlaneTool::CircleObstacle);
    drag(px(25, 100), px(31, 108));  // a 6-8-10 triangle
    ASSERT_EQ(s().obstacles.size(), 2u);
    const auto& c = std::get<Circle>(s().obstacles[1].shape);
    EXPECT_EQ(c.center, Eigen::Vector2d(25, 100));
    EXPECT_DOUBLE_EQ(c.radius, 10.0);
    EXPECT_EQ(s().obstacles[1].id, "obstacle-2");
    EXPECT_EQ(undoSteps(), 1);
}

TEST_F(DragToolTest, ACircleThatEndsUnderHalfAMillimetreIsRefused) {
    use(PlaneTool::CircleObstacle);
    tool->press(px(25, 100));
    tool->move(px(28, 100));       // beyond the click tolerance: a drag
    tool->release(px(25.4, 100));  // back to a 0.4 mm radius
    EXPECT_EQ(s().obstacles.size(), 1u);
    EXPECT_TRUE(lastRefusal().contains("at least 0.5 mm")) << lastRefusal().toStdString();
}

TEST_F(DragToolTest, AnEntryDragSetsThePointAtThePressAndTheAngleAlongTheDrag) {
    use(PlaneTool::Entry);
    drag(px(30, 8), px(33, 18));
    EXPECT_EQ(s().entry.position, Eigen::Vector2d(30, 8));
    EXPECT_DOUBLE_EQ(s().entry.angle_rad, std::atan2(10.0, 3.0));  // 73.3 degrees
    EXPECT_EQ(lastUndoText(), "Set entry point");
}

TEST_F(DragToolTest, AnEntryClickMovesThePointAndKeepsTheAngle) {
    use(PlaneTool::Entry);
    click(px(30, 8));
    EXPECT_EQ(s().entry.position, Eigen::Vector2d(30, 8));
    EXPECT_DOUBLE_EQ(s().entry.angle_rad, degToRad(90.0));
}

TEST_F(DragToolTest, SnappingTurnsTheEntryAngleToWholeFiveDegrees) {
    context.snapping = {true, 1.0};
    use(PlaneTool::Entry);
    drag(px(30, 8), px(50, 29));  // atan2(21, 20) = 46.4 degrees
    EXPECT_NEAR(radToDeg(s().entry.angle_rad), 45.0, 1e-12);
}

TEST_F(DragToolTest, TheLockedEntryRefusesThePressAndStartsNothing) {
    context.entry_locked = true;
    use(PlaneTool::Entry);
    EXPECT_EQ(tool->press(px(30, 8)), "refused (entry locked)");
    EXPECT_FALSE(tool->inProgress());
    tool->move(px(40, 18));
    tool->release(px(40, 18));
    EXPECT_EQ(s().entry.position, Eigen::Vector2d(40, 5));
    EXPECT_EQ(undoSteps(), 0);
    ASSERT_EQ(refused->count(), 1);
    EXPECT_TRUE(lastRefusal().contains("cannot move during an insertion"));
}

TEST_F(DragToolTest, ATargetClickKeepsTheRadiusAndADragSetsIt) {
    use(PlaneTool::Target);
    click(px(70, 110));
    EXPECT_EQ(s().target.position, Eigen::Vector2d(70, 110));
    EXPECT_EQ(s().target.radius_mm, 1.0);
    drag(px(72, 112), px(76, 115));  // 3-4-5
    EXPECT_EQ(s().target.position, Eigen::Vector2d(72, 112));
    EXPECT_DOUBLE_EQ(s().target.radius_mm, 5.0);
    EXPECT_EQ(undoSteps(), 2);
}

TEST_F(DragToolTest, ATipDragEmitsThePressedPointAndTheDragsHeadingAndEditsNothing) {
    use(PlaneTool::TipCorrection);
    tool->press(px(45, 60));
    tool->move(px(48, 90));
    ASSERT_TRUE(tool->gesture().tip.has_value());  // drawn while dragged
    EXPECT_DOUBLE_EQ(tool->gesture().tip->angle_rad, std::atan2(30.0, 3.0));
    EXPECT_EQ(tool->preview(), nullptr);
    tool->release(px(48, 90));
    ASSERT_EQ(corrected->count(), 1);
    const auto tip = corrected->at(0).at(0).value<Configuration>();
    EXPECT_EQ(tip.position, Eigen::Vector2d(45, 60));
    EXPECT_DOUBLE_EQ(tip.angle_rad, std::atan2(30.0, 3.0));
    EXPECT_FALSE(tool->gesture().tip.has_value());
    EXPECT_EQ(undoSteps(), 0);
}

TEST_F(DragToolTest, ATipClickKeepsTheMeasuredElseThePredictedElseTheEntryOrientation) {
    use(PlaneTool::TipCorrection);
    click(px(45, 60));
    overlays.predicted_tip = Configuration{{44, 58}, degToRad(70)};
    click(px(45, 60));
    overlays.measured_tip = Configuration{{44, 58}, degToRad(80)};
    click(px(45, 60));
    ASSERT_EQ(corrected->count(), 3);
    EXPECT_DOUBLE_EQ(corrected->at(0).at(0).value<Configuration>().angle_rad, degToRad(90));
    EXPECT_DOUBLE_EQ(corrected->at(1).at(0).value<Configuration>().angle_rad, degToRad(70));
    EXPECT_DOUBLE_EQ(corrected->at(2).at(0).value<Configuration>().angle_rad, degToRad(80));
}

TEST_F(DragToolTest, APanDragMovesTheViewByTheDragAndEditsNothing) {
    use(PlaneTool::Pan);
    EXPECT_EQ(tool->cursor().shape(), Qt::OpenHandCursor);
    tool->press(px(10, 10));
    EXPECT_EQ(tool->cursor().shape(), Qt::ClosedHandCursor);
    tool->move(px(20, 25));
    tool->release(px(30, 40));
    EXPECT_EQ(transform.offset(), QPointF(80, 120));  // 20 x 30 mm at 4 px per mm
    EXPECT_EQ(tool->cursor().shape(), Qt::OpenHandCursor);
    EXPECT_EQ(undoSteps(), 0);
}

TEST_F(DragToolTest, CancelAbandonsTheDragAndTheReleaseAfterItEditsNothing) {
    // What Escape does in the console: STOP cancels the view's gesture.
    for (const PlaneTool kind : {PlaneTool::WorkspaceRect, PlaneTool::CircleObstacle,
                                 PlaneTool::Entry, PlaneTool::Target, PlaneTool::TipCorrection}) {
        use(kind);
        tool->press(px(10, 20));
        tool->move(px(40, 60));
        EXPECT_TRUE(tool->inProgress());
        tool->cancel();
        EXPECT_FALSE(tool->inProgress());
        EXPECT_EQ(tool->preview(), nullptr);
        EXPECT_FALSE(tool->gesture().tip.has_value());
        tool->release(px(40, 60));
    }
    EXPECT_TRUE(needlesteer::test::sameScenario(s(), needlesteer::test::sampleScenario()));
    EXPECT_EQ(undoSteps(), 0);
    EXPECT_EQ(corrected->count(), 0);
}

TEST_F(DragToolTest, EveryToolShowsItsOwnCursorAndHint) {
    use(PlaneTool::Entry);
    EXPECT_EQ(tool->cursor().shape(), Qt::BitmapCursor);  // the green 'E' crosshair
    EXPECT_EQ(tool->cursor().hotSpot(), QPoint(15, 15));
    EXPECT_TRUE(tool->hint().startsWith("Entry:"));
    use(PlaneTool::TipCorrection);
    EXPECT_TRUE(tool->hint().startsWith("Tip correction:"));
}

}  // namespace
}  // namespace needlesteer::widgets
