// The view's side of the tools (plane_view_input.cpp): which tool gets the mouse, the
// middle-button pan in every tool, the cursor and the preview the view shows. Real events
// through QTest; the tools' own numbers are in the *_tool_test.cpp files.
#include <gtest/gtest.h>
#include <QImage>
#include <QPainter>
#include <QSignalSpy>
#include <QTest>

#include "tests/support/gui_helpers.h"
#include "tests/support/sample_scenario.h"
#include "widgets/view/plane_view.h"

namespace needlesteer::widgets {
namespace {

using test::click;

class PlaneViewInputTest : public ::testing::Test {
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
    void middleDrag(const QPoint& from, const QPoint& to) {
        QTest::mousePress(view.get(), Qt::MiddleButton, Qt::NoModifier, from);
        test::sendMouseMove(view.get(), to, Qt::MiddleButton);
        QTest::mouseRelease(view.get(), Qt::MiddleButton, Qt::NoModifier, to);
    }

    ScenarioDocument doc;
    std::unique_ptr<PlaneView> view;
};

TEST_F(PlaneViewInputTest, TheMiddleButtonPansInAPolygonToolAndKeepsItsCorners) {
    view->setTool(PlaneTool::PolygonObstacle);
    click(view.get(), at(10, 30));
    click(view.get(), at(30, 30));
    const QPointF offset = view->viewTransform().offset();
    middleDrag(QPoint(300, 300), QPoint(340, 270));
    EXPECT_EQ(view->viewTransform().offset() - offset, QPointF(40, -30));
    EXPECT_TRUE(view->gestureInProgress());  // the two corners are still there
    EXPECT_EQ(view->tool(), PlaneTool::PolygonObstacle);
    click(view.get(), at(20, 45));  // in the panned view: the same plane point
    click(view.get(), at(10, 30));  // closes
    ASSERT_EQ(doc.scenario().obstacles.size(), 2u);
    EXPECT_EQ(std::get<Polygon>(doc.scenario().obstacles[1].shape).vertices.size(), 3u);
}

TEST_F(PlaneViewInputTest, AMiddlePressAbandonsALeftDragWithoutEditing) {
    view->setTool(PlaneTool::WorkspaceRect);
    QTest::mousePress(view.get(), Qt::LeftButton, Qt::NoModifier, at(10, 20));
    test::sendMouseMove(view.get(), at(40, 60), Qt::LeftButton);
    middleDrag(at(40, 60), at(45, 60));
    QTest::mouseRelease(view.get(), Qt::LeftButton, Qt::NoModifier, at(45, 60));
    EXPECT_EQ(doc.undoStack()->count(), 0);
    EXPECT_FALSE(view->gestureInProgress());
}

TEST_F(PlaneViewInputTest, ARightPressAbandonsADragAndClosesAPolygon) {
    view->setTool(PlaneTool::CircleObstacle);
    QTest::mousePress(view.get(), Qt::LeftButton, Qt::NoModifier, at(25, 100));
    test::sendMouseMove(view.get(), at(31, 108), Qt::LeftButton);
    QTest::mousePress(view.get(), Qt::RightButton, Qt::NoModifier, at(31, 108));
    EXPECT_FALSE(view->gestureInProgress());
    QTest::mouseRelease(view.get(), Qt::LeftButton, Qt::NoModifier, at(31, 108));
    EXPECT_EQ(doc.scenario().obstacles.size(), 1u);

    view->setTool(PlaneTool::WorkspacePolygon);
    click(view.get(), at(0, 0));
    click(view.get(), at(90, 0));
    click(view.get(), at(45, 140));
    QTest::mouseClick(view.get(), Qt::RightButton, Qt::NoModifier, at(60, 60));
    EXPECT_EQ(doc.scenario().workspace.polygon.vertices.size(), 3u);
    EXPECT_FALSE(doc.scenario().workspace.is_rect);
}

TEST_F(PlaneViewInputTest, TheCursorFollowsTheToolAndItsGesture) {
    view->setTool(PlaneTool::Entry);
    EXPECT_EQ(view->cursor().shape(), Qt::BitmapCursor);  // the entry's crosshair
    view->setTool(PlaneTool::Pan);
    EXPECT_EQ(view->cursor().shape(), Qt::OpenHandCursor);
    QTest::mousePress(view.get(), Qt::LeftButton, Qt::NoModifier, QPoint(300, 300));
    EXPECT_EQ(view->cursor().shape(), Qt::ClosedHandCursor);
    QTest::mouseRelease(view.get(), Qt::LeftButton, Qt::NoModifier, QPoint(310, 300));
    EXPECT_EQ(view->cursor().shape(), Qt::OpenHandCursor);
    view->setTool(PlaneTool::Select);
    test::sendMouseMove(view.get(), at(50, 70), Qt::NoButton);  // over the obstacle
    EXPECT_EQ(view->cursor().shape(), Qt::SizeAllCursor);
    test::sendMouseMove(view.get(), at(20, 100), Qt::NoButton);
    EXPECT_EQ(view->cursor().shape(), Qt::ArrowCursor);
}

TEST_F(PlaneViewInputTest, StopDuringAPanGivesTheOpenHandBack) {
    view->setTool(PlaneTool::Pan);
    QTest::mousePress(view.get(), Qt::LeftButton, Qt::NoModifier, QPoint(300, 300));
    view->cancelGesture();  // the console's STOP
    EXPECT_EQ(view->cursor().shape(), Qt::OpenHandCursor);
    EXPECT_FALSE(view->gestureInProgress());
    QTest::mouseRelease(view.get(), Qt::LeftButton, Qt::NoModifier, QPoint(310, 300));
}

TEST_F(PlaneViewInputTest, TheViewDrawsTheToolsPreviewAndTheDocumentWaits) {
    view->setTool(PlaneTool::Target);
    QTest::mousePress(view.get(), Qt::LeftButton, Qt::NoModifier, at(70, 110));
    QImage during(view->size(), QImage::Format_RGB32);
    {
        QPainter painter(&during);
        view->render(painter, during.size());
    }
    EXPECT_EQ(doc.scenario().target.position, Eigen::Vector2d(60, 125));  // not yet
    QTest::mouseRelease(view.get(), Qt::LeftButton, Qt::NoModifier, at(70, 110));
    QImage after(view->size(), QImage::Format_RGB32);
    {
        QPainter painter(&after);
        view->render(painter, after.size());
    }
    EXPECT_NEAR(doc.scenario().target.position.x(), 70, 0.25);
    // The preview drew the target where the release put it: the same frame.
    EXPECT_EQ(during, after);
}

TEST_F(PlaneViewInputTest, RefusalsAndTipCorrectionsComeOutOfTheView) {
    QSignalSpy refused(view.get(), &PlaneView::editRefused);
    QSignalSpy corrected(view.get(), &PlaneView::tipCorrected);
    QSignalSpy clicked(view.get(), &PlaneView::clicked);
    view->setEntryLocked(true);
    view->setTool(PlaneTool::Entry);
    click(view.get(), at(30, 8));
    ASSERT_EQ(refused.count(), 1);
    ASSERT_EQ(clicked.count(), 1);
    EXPECT_EQ(clicked[0][1].toString(), "refused (entry locked)");
    EXPECT_NEAR(clicked[0][2].toDouble(), 30.0, 0.25);
    view->setTool(PlaneTool::TipCorrection);
    click(view.get(), at(45, 60));
    EXPECT_EQ(corrected.count(), 1);
    EXPECT_EQ(clicked[1][0].value<PlaneTool>(), PlaneTool::TipCorrection);
}

}  // namespace
}  // namespace needlesteer::widgets
