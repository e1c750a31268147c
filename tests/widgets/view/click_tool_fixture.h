#pragma once

#include <memory>

#include <gtest/gtest.h>
#include <QSignalSpy>

#include "tests/support/sample_scenario.h"
#include "widgets/common/core_metatypes.h"
#include "widgets/view/click_tool.h"

namespace needlesteer::widgets::test {

// The click tools driven without a view: the events go straight to the tool, synchronously.
// The transform is exactly 4 px per mm with plane (0, 0) at pixel (0, 0), so a point and
// its pixel convert exactly both ways and every expected number is exact.
class ClickToolTest : public ::testing::Test {
  protected:
    static constexpr double kPxPerMm = 4.0;

    ClickToolTest() {
        registerCoreMetaTypes();  // QSignalSpy records the tip's Configuration
        doc.reset(needlesteer::test::sampleScenario(), QString());  // 100 x 150 mm
        transform.fit(QRectF(0, 0, 200, 150), QSizeF(800, 600), 0.0);
        context.document = &doc;
        context.transform = &transform;
        context.overlays = &overlays;
        // As the view does: a change of the document reaches the tool at once.
        QObject::connect(&doc, &ScenarioDocument::changed, [this](ScenarioPart) {
            if (tool) {
                tool->documentChanged();
            }
        });
    }

    void use(PlaneTool kind) {
        tool = makeClickTool(kind, context);
        refused = std::make_unique<QSignalSpy>(tool.get(), &ClickTool::refused);
        corrected = std::make_unique<QSignalSpy>(tool.get(), &ClickTool::tipCorrected);
    }
    static QPointF px(double x_mm, double y_mm) { return {kPxPerMm * x_mm, kPxPerMm * y_mm}; }

    // Press at `from`, move there in `steps` equal steps, release: like a hand, every
    // intermediate point reaches the tool.
    QString drag(const QPointF& from, const QPointF& to, int steps = 4) {
        const QString action = tool->press(from);
        for (int i = 1; i <= steps; ++i) {
            tool->move(from + (to - from) * i / steps);
        }
        tool->release(to);
        return action;
    }
    QString click(const QPointF& at) {
        const QString action = tool->press(at);
        tool->release(at);
        return action;
    }
    QString lastRefusal() const {
        return refused->isEmpty() ? QString() : refused->back().at(0).toString();
    }
    const Scenario& s() const { return doc.scenario(); }
    int undoSteps() { return doc.undoStack()->count(); }
    QString lastUndoText() { return doc.undoStack()->text(doc.undoStack()->count() - 1); }

    ScenarioDocument doc;
    ViewTransform transform;
    PlaneOverlays overlays;
    ToolContext context;
    std::unique_ptr<ClickTool> tool;
    std::unique_ptr<QSignalSpy> refused;
    std::unique_ptr<QSignalSpy> corrected;
};

}  // namespace needlesteer::widgets::test
