#pragma once

#include <optional>
#include <vector>

#include <QWidget>

#include "core/vision/bevel_alignment.h"

// The bevel alignment's evidence: the in-plane curvature each pure insertion showed against
// the holder's roll offset (corrected for the projection's shape, BevelAlignmentRuns::in_plane),
// the fitted kappa cos(theta + phi) through them, and its peak at theta = -phi (the roll that puts
// the bevel in the plane).
namespace needlesteer::widgets {

class BevelPlot : public QWidget {
    Q_OBJECT

  public:
    explicit BevelPlot(QWidget* parent = nullptr);

    // The measured points (offset deg, |kappa| 1/mm) and the fit, when there is one.
    void setData(const std::vector<vision::RolledInsertion>& points,
                 const std::optional<vision::BevelAlignment>& fit);
    void clear();

    QSize sizeHint() const override { return {480, 240}; }

  protected:
    void paintEvent(QPaintEvent* event) override;

  private:
    std::vector<vision::RolledInsertion> points_;
    std::optional<vision::BevelAlignment> fit_;
};

}  // namespace needlesteer::widgets
