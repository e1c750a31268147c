#include <cmath>

#include <gtest/gtest.h>
#include <QSignalSpy>
#include <QTest>

#include "tests/support/gui_helpers.h"
#include "tests/support/sample_scenario.h"
#include "widgets/view/plane_view.h"

namespace needlesteer::widgets {
namespace {

using test::click;
using test::drag;

// One pixel is 1 / 3.3 mm at the fitted zoom; rounding a plane point to a pixel moves it
// by at most half a pixel diagonal.
constexpr double kPixelTolMm = 0.25;

class PlaneViewTest : public ::testing::Test {
  protected:
    void SetUp() override {
        doc.reset(test::sampleScenario(), QString());
        view = std::make_unique<PlaneView>(&doc);
        view->resize(800, 600);
        view->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(view.get()));
        view->fitToScene();
    }
    QPoint at(double x_mm, double y_mm) const { return view->widgetPoint({x_mm, y_mm}); }
    const Scenario& s() const { return doc.scenario(); }

    ScenarioDocument doc;
    std::unique_ptr<PlaneView> view;
};

TEST_F(PlaneViewTest, SnappingIsOffByDefaultAndTheSelectToolIsActive) {
    EXPECT_FALSE(view->snapping());
    EXPECT_EQ(view->tool(), PlaneTool::Select);
    EXPECT_GT(view->viewTransform().scale(), 3.0);  // the 116 x 166 mm scene fills the view
}

TEST_F(PlaneViewTest, DraggingCornerToCornerDrawsTheWorkspaceRectangle) {
    view->setTool(PlaneTool::WorkspaceRect);
    drag(view.get(), at(10, 20), at(90, 140));
    ASSERT_EQ(doc.undoStack()->count(), 1);
    const Workspace& w = s().workspace;
    EXPECT_TRUE(w.is_rect);
    ASSERT_EQ(w.polygon.vertices.size(), 4u);
    EXPECT_NEAR(w.polygon.vertices[0].x(), 10, kPixelTolMm);
    EXPECT_NEAR(w.polygon.vertices[0].y(), 20, kPixelTolMm);
    EXPECT_NEAR(w.polygon.vertices[2].x(), 90, kPixelTolMm);
    EXPECT_NEAR(w.polygon.vertices[2].y(), 140, kPixelTolMm);
}

TEST_F(PlaneViewTest, DraggingBottomUpGivesTheSameRectangle) {
    view->setTool(PlaneTool::WorkspaceRect);
    drag(view.get(), at(90, 140), at(10, 20));
    EXPECT_NEAR(s().workspace.polygon.vertices[0].x(), 10, kPixelTolMm);
    EXPECT_NEAR(s().workspace.polygon.vertices[2].y(), 140, kPixelTolMm);
}

TEST_F(PlaneViewTest, SnappingPutsPointsOnTheGrid) {
    view->setSnapping(true);
    view->setGridStepMm(5.0);
    view->setTool(PlaneTool::WorkspaceRect);
    drag(view.get(), at(9.4, 21.1), at(88.6, 141.7));
    const auto& v = s().workspace.polygon.vertices;
    EXPECT_EQ(v[0], Eigen::Vector2d(10, 20));
    EXPECT_EQ(v[2], Eigen::Vector2d(90, 140));
}

TEST_F(PlaneViewTest, PressAndDragAddsACircleObstacle) {
    view->setTool(PlaneTool::CircleObstacle);
    drag(view.get(), at(25, 100), at(31, 108));  // radius 10
    ASSERT_EQ(s().obstacles.size(), 2u);
    const auto& c = std::get<Circle>(s().obstacles[1].shape);
    EXPECT_NEAR(c.center.x(), 25, kPixelTolMm);
    EXPECT_NEAR(c.center.y(), 100, kPixelTolMm);
    EXPECT_NEAR(c.radius, 10, 2 * kPixelTolMm);
    EXPECT_FALSE(s().obstacles[1].id.empty());
}

TEST_F(PlaneViewTest, AClickWithoutDragDoesNotAddADegenerateCircleAndSaysWhy) {
    QSignalSpy refused(view.get(), &PlaneView::editRefused);
    view->setTool(PlaneTool::CircleObstacle);
    click(view.get(), at(25, 100));
    EXPECT_EQ(s().obstacles.size(), 1u);
    EXPECT_EQ(doc.undoStack()->count(), 0);
    ASSERT_EQ(refused.count(), 1);
    EXPECT_TRUE(refused[0][0].toString().contains("drag out a radius"));
}

TEST_F(PlaneViewTest, ClickingCornersAndTheFirstCornerAgainAddsAPolygonObstacle) {
    view->setTool(PlaneTool::PolygonObstacle);
    click(view.get(), at(10, 30));
    click(view.get(), at(30, 30));
    click(view.get(), at(20, 45));
    EXPECT_TRUE(view->gestureInProgress());
    EXPECT_EQ(s().obstacles.size(), 1u);  // nothing added before it is closed
    click(view.get(), at(10.5, 30.5));    // near the first corner: closes
    ASSERT_EQ(s().obstacles.size(), 2u);
    const auto& p = std::get<Polygon>(s().obstacles[1].shape);
    ASSERT_EQ(p.vertices.size(), 3u);
    EXPECT_NEAR(p.vertices[1].x(), 30, kPixelTolMm);
    EXPECT_NEAR(p.vertices[2].y(), 45, kPixelTolMm);
    EXPECT_FALSE(view->gestureInProgress());
}

TEST_F(PlaneViewTest, BackspaceTakesBackACornerAndEnterClosesThePolygonWorkspace) {
    view->setTool(PlaneTool::WorkspacePolygon);
    click(view.get(), at(0, 0));
    click(view.get(), at(100, 0));
    click(view.get(), at(55, 55));  // a wrong corner
    QTest::keyClick(view.get(), Qt::Key_Backspace);
    click(view.get(), at(100, 150));
    click(view.get(), at(0, 150));
    QTest::keyClick(view.get(), Qt::Key_Return);
    const Workspace& w = s().workspace;
    EXPECT_FALSE(w.is_rect);
    ASSERT_EQ(w.polygon.vertices.size(), 4u);
    EXPECT_NEAR(w.polygon.vertices[2].x(), 100, kPixelTolMm);
    EXPECT_NEAR(w.polygon.vertices[2].y(), 150, kPixelTolMm);
}

TEST_F(PlaneViewTest, ASelfCrossingPolygonIsRefusedAndKeptForFixing) {
    QSignalSpy refused(view.get(), &PlaneView::editRefused);
    view->setTool(PlaneTool::PolygonObstacle);
    click(view.get(), at(10, 30));
    click(view.get(), at(30, 50));
    click(view.get(), at(30, 30));
    click(view.get(), at(10, 50));
    QTest::keyClick(view.get(), Qt::Key_Return);
    EXPECT_EQ(s().obstacles.size(), 1u);
    ASSERT_EQ(refused.count(), 1);
    EXPECT_TRUE(refused[0][0].toString().contains("self-intersecting"));
    EXPECT_TRUE(view->gestureInProgress());
}

TEST_F(PlaneViewTest, PressAndDragSetsTheEntryPointAndItsAngle) {
    view->setTool(PlaneTool::Entry);
    drag(view.get(), at(30, 8), at(40, 18));  // 45 degrees, down and right
    EXPECT_NEAR(s().entry.position.x(), 30, kPixelTolMm);
    EXPECT_NEAR(s().entry.position.y(), 8, kPixelTolMm);
    EXPECT_NEAR(radToDeg(s().entry.angle_rad), 45.0, 1.5);
}

TEST_F(PlaneViewTest, AClickSetsTheTargetAndADragItsRadius) {
    view->setTool(PlaneTool::Target);
    click(view.get(), at(70, 110));
    EXPECT_NEAR(s().target.position.x(), 70, kPixelTolMm);
    EXPECT_NEAR(s().target.position.y(), 110, kPixelTolMm);
    EXPECT_EQ(s().target.radius_mm, 1.0);  // a click keeps the radius
    drag(view.get(), at(72, 112), at(76, 112));
    EXPECT_NEAR(s().target.radius_mm, 4.0, 2 * kPixelTolMm);
    EXPECT_EQ(doc.undoStack()->count(), 2);
}

TEST_F(PlaneViewTest, SelectToolMovesAnObstacleAndDeleteRemovesIt) {
    drag(view.get(), at(50, 70), at(60, 80));
    const auto& c = std::get<Circle>(s().obstacles[0].shape);
    EXPECT_NEAR(c.center.x(), 60, kPixelTolMm);
    EXPECT_NEAR(c.center.y(), 80, kPixelTolMm);
    EXPECT_EQ(c.radius, 8.0);
    EXPECT_EQ(view->selection().kind, PlaneSelection::Kind::Obstacle);
    QTest::keyClick(view.get(), Qt::Key_Delete);
    EXPECT_TRUE(s().obstacles.empty());
    doc.undoStack()->undo();
    ASSERT_EQ(s().obstacles.size(), 1u);
    EXPECT_NEAR(std::get<Circle>(s().obstacles[0].shape).center.x(), 60, kPixelTolMm);
    doc.undoStack()->undo();
    EXPECT_EQ(std::get<Circle>(s().obstacles[0].shape).center, Eigen::Vector2d(50, 70));
}

TEST_F(PlaneViewTest, DraggingACircleRimResizesIt) {
    drag(view.get(), at(58, 70), at(62, 70));
    EXPECT_NEAR(std::get<Circle>(s().obstacles[0].shape).radius, 12.0, 2 * kPixelTolMm);
}

TEST_F(PlaneViewTest, DraggingTheEntryArrowTurnsIt) {
    // The handle sits kEntryHandlePx along the heading (straight down).
    const QPoint entry = at(40, 5);
    const QPoint handle = entry + QPoint(0, static_cast<int>(kEntryHandlePx));
    const QPoint right_down = entry + QPoint(40, 40);
    drag(view.get(), handle, right_down);
    EXPECT_NEAR(radToDeg(s().entry.angle_rad), 45.0, 1.5);
    EXPECT_EQ(s().entry.position, Eigen::Vector2d(40, 5));
}

TEST_F(PlaneViewTest, ArrowKeysNudgeTheSelectionInOneUndoStep) {
    click(view.get(), at(60, 125));  // the target
    ASSERT_EQ(view->selection().kind, PlaneSelection::Kind::Target);
    for (int i = 0; i < 4; ++i) {
        QTest::keyClick(view.get(), Qt::Key_Right);
    }
    QTest::keyClick(view.get(), Qt::Key_Down, Qt::ShiftModifier);
    EXPECT_DOUBLE_EQ(s().target.position.x(), 62.0);
    EXPECT_DOUBLE_EQ(s().target.position.y(), 130.0);
    EXPECT_EQ(doc.undoStack()->count(), 1);
}

TEST_F(PlaneViewTest, TipCorrectionEmitsTheTipAndLeavesTheScenarioAlone) {
    QSignalSpy corrected(view.get(), &PlaneView::tipCorrected);
    view->setTool(PlaneTool::TipCorrection);
    drag(view.get(), at(45, 60), at(45 + 3, 60 + 30));  // heading atan2(30, 3)
    ASSERT_EQ(corrected.count(), 1);
    const auto tip = corrected[0][0].value<Configuration>();
    EXPECT_NEAR(tip.position.x(), 45, kPixelTolMm);
    EXPECT_NEAR(tip.position.y(), 60, kPixelTolMm);
    EXPECT_NEAR(radToDeg(tip.angle_rad), radToDeg(std::atan2(30.0, 3.0)), 1.0);
    EXPECT_EQ(doc.undoStack()->count(), 0);
}

TEST_F(PlaneViewTest, ATipClickWithoutDragKeepsTheMeasuredOrientation) {
    view->setMeasuredTip(Configuration{{44, 58}, degToRad(80)}, false);
    QSignalSpy corrected(view.get(), &PlaneView::tipCorrected);
    view->setTool(PlaneTool::TipCorrection);
    click(view.get(), at(45, 60));
    ASSERT_EQ(corrected.count(), 1);
    EXPECT_NEAR(radToDeg(corrected[0][0].value<Configuration>().angle_rad), 80.0, 1e-9);
}

TEST_F(PlaneViewTest, CancelGestureAbandonsADragWithoutEditing) {
    view->setTool(PlaneTool::WorkspaceRect);
    QTest::mousePress(view.get(), Qt::LeftButton, Qt::NoModifier, at(10, 10));
    test::sendMouseMove(view.get(), at(50, 50), Qt::LeftButton);
    EXPECT_TRUE(view->gestureInProgress());
    view->cancelGesture();
    QTest::mouseRelease(view.get(), Qt::LeftButton, Qt::NoModifier, at(50, 50));
    EXPECT_EQ(doc.undoStack()->count(), 0);
    EXPECT_EQ(s().workspace.polygon.vertices[2], Eigen::Vector2d(100, 150));
}

TEST_F(PlaneViewTest, ManyDataUpdatesBetweenFramesCostOnePaint) {
    QTest::qWait(2 * PlaneView::kRepaintIntervalMs);  // let the first frames settle
    const int before = view->paintCount();
    for (int i = 0; i < 500; ++i) {
        view->setPredictedTip(Configuration{{40.0, 5.0 + 0.1 * i}, degToRad(90)});
    }
    EXPECT_EQ(view->paintCount(), before);  // setters never paint by themselves
    QTRY_VERIFY_WITH_TIMEOUT(view->paintCount() > before, 2000);
    EXPECT_EQ(view->paintCount(), before + 1);
    // The diagnostics panel's figure: a real duration, not a placeholder.
    EXPECT_GT(view->medianPaintMs(), 0.0);
    EXPECT_LT(view->medianPaintMs(), 1000.0);
}

TEST(ViewTransform, ZoomKeepsThePointUnderTheCursorAndFitShowsTheRect) {
    ViewTransform t;
    t.fit(QRectF(0, 0, 100, 50), QSizeF(420, 420), 10.0);
    EXPECT_DOUBLE_EQ(t.scale(), 4.0);
    EXPECT_DOUBLE_EQ(t.toWidget({50, 25}).x(), 210.0);
    EXPECT_DOUBLE_EQ(t.toWidget({50, 25}).y(), 210.0);
    const QPointF cursor(100, 300);
    const Eigen::Vector2d under = t.toPlane(cursor);
    t.zoomAround(cursor, 2.5);
    EXPECT_DOUBLE_EQ(t.scale(), 10.0);
    EXPECT_NEAR((t.toPlane(cursor) - under).norm(), 0.0, 1e-12);
    t.zoomAround(cursor, 1e6);
    EXPECT_DOUBLE_EQ(t.scale(), ViewTransform::kMaxScale);
}

}  // namespace
}  // namespace needlesteer::widgets
