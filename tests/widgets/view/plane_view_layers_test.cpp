// The view caches its scene layer (workspace, obstacles, plans) as an image between changes
// (plane_painter.h). These tests hold the cache to the only thing that matters: the view
// looks exactly as if everything were painted directly, after every kind of change.
#include <algorithm>
#include <cstdlib>

#include <gtest/gtest.h>
#include <QImage>
#include <QPainter>
#include <QTest>

#include "tests/support/sample_scenario.h"
#include "widgets/view/plane_view.h"

namespace needlesteer::widgets {
namespace {

class PlaneViewLayersTest : public ::testing::Test {
  protected:
    void SetUp() override {
        doc.reset(test::sampleScenario(), QString());
        view = std::make_unique<PlaneView>(&doc);
        view->resize(640, 720);
        view->fitToScene();
    }

    QImage viaView() const {
        QImage image(view->size(), QImage::Format_RGB32);
        QPainter painter(&image);
        view->render(painter, image.size());
        return image;
    }

    // The same frame without any cache: paintPlaneScene from the view's public state.
    QImage direct() const {
        QImage image(view->size(), QImage::Format_RGB32);
        QPainter painter(&image);
        PlaneScene scene;
        scene.scenario = &doc.scenario();
        scene.overlays = &view->overlays();
        scene.selection = view->selection();
        scene.hint = toolHint(view->tool());
        paintPlaneScene(painter, view->viewTransform(), image.size(), scene);
        return image;
    }

    // The largest difference of any colour channel between two frames of equal size.
    static int largestDifference(const QImage& a, const QImage& b) {
        int worst = 0;
        for (int y = 0; y < a.height(); ++y) {
            const auto* pa = reinterpret_cast<const QRgb*>(a.constScanLine(y));
            const auto* pb = reinterpret_cast<const QRgb*>(b.constScanLine(y));
            for (int x = 0; x < a.width(); ++x) {
                worst = std::max({worst, std::abs(qRed(pa[x]) - qRed(pb[x])),
                                  std::abs(qGreen(pa[x]) - qGreen(pb[x])),
                                  std::abs(qBlue(pa[x]) - qBlue(pb[x]))});
            }
        }
        return worst;
    }

    QRgb pixelAt(const QImage& image, double x_mm, double y_mm) const {
        return image.pixel(view->widgetPoint({x_mm, y_mm}));
    }

    // Compositing the cached premultiplied layer rounds each channel at most by a step or
    // two; a missing or stale overlay differs by tens.
    static constexpr int kRounding = 3;

    ScenarioDocument doc;
    std::unique_ptr<PlaneView> view;
};

Polyline line(Eigen::Vector2d a, Eigen::Vector2d b) {
    Polyline out;
    for (int i = 0; i <= 50; ++i) {
        out.push_back(a + (b - a) * (i / 50.0));
    }
    return out;
}

TEST_F(PlaneViewLayersTest, TheCachedFrameMatchesDirectPaintingAfterEveryKindOfChange) {
    EXPECT_LE(largestDifference(viaView(), direct()), kRounding) << "first frame";

    view->setCurrentPlan(line({40, 5}, {60, 125}), true);
    const QImage with_plan = viaView();
    EXPECT_LE(largestDifference(with_plan, direct()), kRounding) << "a plan";
    EXPECT_EQ(with_plan, viaView()) << "an unchanged view paints the same frame";

    view->setEarlierPlans({line({20, 10}, {20, 140})});
    EXPECT_LE(largestDifference(viaView(), direct()), kRounding) << "an earlier plan";

    ASSERT_TRUE(doc.addObstacle({"new", Circle{{80.0, 40.0}, 6.0}}));
    const QImage edited = viaView();
    EXPECT_LE(largestDifference(edited, direct()), kRounding) << "an edit";
    doc.undoStack()->undo();
    EXPECT_LE(largestDifference(viaView(), direct()), kRounding) << "its undo";
    EXPECT_GT(largestDifference(edited, viaView()), 20) << "the undone obstacle is gone";

    view->zoomBy(1.25);
    EXPECT_LE(largestDifference(viaView(), direct()), kRounding) << "a zoom";

    view->setCurrentPlan({}, true);
    view->setEarlierPlans({});
    EXPECT_LE(largestDifference(viaView(), direct()), kRounding) << "plans cleared";
}

// The tracker's region of interest: a dashed box over the view while tracking follows the
// needle, gone when it is cleared.
TEST_F(PlaneViewLayersTest, TheTrackersRegionIsDrawnWhileSetAndGoneWhenCleared) {
    const QImage none = viaView();
    view->setTrackerRegion(Eigen::AlignedBox2d(Eigen::Vector2d(30, 20), Eigen::Vector2d(70, 90)));
    ASSERT_TRUE(view->overlays().tracker_region);
    const QImage boxed = viaView();
    EXPECT_LE(largestDifference(boxed, direct()), kRounding);
    // Its left edge, between two dashes or on one: some of the edge's pixels changed.
    int changed = 0;
    for (double y = 30.0; y <= 80.0; y += 0.5) {
        changed += pixelAt(boxed, 30.0, y) != pixelAt(none, 30.0, y) ? 1 : 0;
    }
    EXPECT_GT(changed, 20);
    // Far inside it nothing is drawn.
    EXPECT_EQ(pixelAt(boxed, 50.0, 60.0), pixelAt(none, 50.0, 60.0));
    view->setTrackerRegion(std::nullopt);
    EXPECT_FALSE(view->overlays().tracker_region);
    EXPECT_LE(largestDifference(viaView(), none), kRounding);
}

TEST_F(PlaneViewLayersTest, ANewPlanIsDrawnAtOnceAndTheOldOneIsGone) {
    view->setCurrentPlan(line({20, 10}, {20, 140}), true);
    const QImage first = viaView();
    view->setCurrentPlan(line({85, 10}, {85, 140}), true);
    const QImage second = viaView();
    EXPECT_NE(pixelAt(first, 20, 100), pixelAt(second, 20, 100));
    EXPECT_NE(pixelAt(first, 85, 100), pixelAt(second, 85, 100));
}

TEST_F(PlaneViewLayersTest, OnlyTheLatestEarlierPlansAreDrawn) {
    const QImage none = viaView();
    std::vector<Polyline> earlier;
    const int n = static_cast<int>(kEarlierPlansShown) + 2;
    for (int i = 0; i < n; ++i) {
        const double x = 8.0 + 6.0 * i;  // clear of the obstacle at x 50 +- 9 below y 60
        earlier.push_back(line({x, 10}, {x, 50}));
    }
    view->setEarlierPlans(earlier);
    const QImage shown = viaView();
    EXPECT_EQ(pixelAt(shown, 8.0, 30), pixelAt(none, 8.0, 30)) << "the oldest is not drawn";
    EXPECT_EQ(pixelAt(shown, 14.0, 30), pixelAt(none, 14.0, 30)) << "nor the second oldest";
    const double newest = 8.0 + 6.0 * (n - 1);
    EXPECT_NE(pixelAt(shown, newest, 30), pixelAt(none, newest, 30)) << "the newest is";
}

}  // namespace
}  // namespace needlesteer::widgets
