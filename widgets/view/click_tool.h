#pragma once

#include <cmath>
#include <memory>

#include <QCursor>
#include <QObject>
#include <QPointF>
#include <QString>

#include "core/geometry/configuration.h"
#include "core/scenario/scenario.h"
#include "widgets/view/plane_painter.h"
#include "widgets/view/plane_tool.h"
#include "widgets/view/tool_context.h"

namespace needlesteer::widgets {

// How close (widget pixels) a press must be to a point to grab it, or to a polygon's first
// corner to close it.
constexpr double kGrabPx = 9.0;

inline double pixelDistance(const QPointF& a, const QPointF& b) {
    return std::hypot(a.x() - b.x(), a.y() - b.y());
}

// The heading of a drag along `v` (plane mm; y down, so positive angles turn clockwise on
// screen, as the scenario's angles do).
inline double headingOf(const Eigen::Vector2d& v) {
    return std::atan2(v.y(), v.x());
}

// One click tool of the plane view (plane_tool.h): the state machine of its gesture, fed
// with the view's mouse and keyboard events in widget pixels. Every edit it makes goes
// through the document's undo stack; what it is drawing shows through preview() and
// gesture() until the gesture ends.
class ClickTool : public QObject {
    Q_OBJECT

  public:
    ClickTool(PlaneTool kind, ToolContext& context);

    PlaneTool kind() const { return kind_; }
    QString hint() const { return toolHint(kind_); }

    // A left press. Returns what it started ("move obstacle", "add corner", "pan"...), for
    // the session record.
    virtual QString press(const QPointF& px) = 0;
    // The cursor moved, during a drag or hovering.
    virtual void move(const QPointF& px) = 0;
    virtual void release(const QPointF& px) = 0;
    // A left double-click: false when it is just another press for this tool.
    virtual bool doubleClick(const QPointF& px);
    // A right press: false when the tool has no use for it (the view then abandons the
    // gesture).
    virtual bool rightPress();
    // Delete, Backspace, Return, Enter or an arrow key.
    virtual void key(int key, Qt::KeyboardModifiers modifiers);
    // Abandons the gesture in progress without editing anything.
    virtual void cancel() = 0;
    // The document changed during the gesture (an undo, an edit from elsewhere).
    virtual void documentChanged();

    // A button is held on the tool.
    virtual bool dragging() const = 0;
    // A drag, or a shape drawn click by click.
    virtual bool inProgress() const;
    // The scenario as the gesture in progress would leave it; null when it edits nothing.
    virtual const Scenario* preview() const;
    // What the gesture in progress draws on top of the scenario.
    virtual GesturePreview gesture() const;
    // The tool's crosshair (tool_cursors.h) unless a tool says otherwise.
    virtual QCursor cursor() const;

  signals:
    // An edit the document or the tool refused, in words for the operator.
    void refused(const QString& why);
    // The operator gave the tip's position and orientation (tip correction tool).
    void tipCorrected(const needlesteer::Configuration& tip);

  protected:
    ToolContext& context() const { return context_; }
    ScenarioDocument& document() const { return *context_.document; }
    const ViewTransform& transform() const { return *context_.transform; }

  private:
    PlaneTool kind_;
    ToolContext& context_;
    QCursor cursor_;  // painted once: a crosshair is a pixmap
};

// The tool of `kind`, working on `context`.
std::unique_ptr<ClickTool> makeClickTool(PlaneTool kind, ToolContext& context);

}  // namespace needlesteer::widgets
