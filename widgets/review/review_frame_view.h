#pragma once

#include <QImage>
#include <QWidget>

#include <cstdint>
#include <optional>
#include <vector>

#include "core/control/telemetry.h"
#include "core/session/event_payloads.h"

// The recorded camera frame of the replay instant with a simple overlay of that instant,
// drawn from the session alone: workspace, obstacles (and their safety margin), target,
// entry, the plan in force (earlier plans faded), the model tip and the measured tip with
// their orientation. Plane millimetres map to frame pixels by the session's pixels_per_mm
// (the rectified frame's origin is the plane origin). Without a picture (no video, or a
// damaged frame) the overlay is drawn on a neutral background fitted to the workspace, with
// a note saying why.
// (The console's widgets/view has the full image view with overlays; this review view is
// deliberately small and self-contained until the two are merged.)
namespace needlesteer::review {

class ReviewFrameView : public QWidget {
    Q_OBJECT

  public:
    explicit ReviewFrameView(QWidget* parent = nullptr);

    // The frame on screen; `picture` may be null (then `note` says why).
    void setFrame(const QImage& picture, std::optional<std::int64_t> frame_index,
                  std::optional<double> frame_t_s, const QString& note);
    void setOverlay(const RecordedScene& scene, const std::vector<RecordedPlan>& plans,
                    const std::optional<TelemetrySample>& sample, double pixels_per_mm);

    // What is shown, for tests and the status line.
    const QImage& picture() const { return picture_; }
    std::optional<std::int64_t> shownFrameIndex() const { return frame_index_; }
    std::optional<double> shownFrameTime() const { return frame_t_s_; }
    const QString& note() const { return note_; }

    QSize sizeHint() const override { return {800, 450}; }

  protected:
    void paintEvent(QPaintEvent* event) override;

  private:
    QImage picture_;
    std::optional<std::int64_t> frame_index_;
    std::optional<double> frame_t_s_;
    QString note_;
    RecordedScene scene_;
    std::vector<std::vector<QPointF>> plan_paths_mm_;  // oldest first; last in force
    std::optional<TelemetrySample> sample_;
    double pixels_per_mm_ = 0.0;
};

}  // namespace needlesteer::review
