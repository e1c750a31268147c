#pragma once

#include <vector>

#include <QImage>
#include <QPointF>
#include <QWidget>
#include <opencv2/core.hpp>

// A camera image scaled to fit, with what the wizard found on it: the detected chessboard
// corners (the first one marked, so the operator sees the board's orientation) or a grid
// every `grid_px` pixels on a rectified image.
namespace needlesteer::widgets {

class FramePreview : public QWidget {
    Q_OBJECT

  public:
    explicit FramePreview(QWidget* parent = nullptr);

    void setImage(const cv::Mat& image);  // 8-bit BGR or grey; copied
    void setCorners(const std::vector<cv::Point2f>& corners, bool found);
    void setGrid(double grid_px);             // 0: none
    void setMessage(const QString& message);  // shown when there is no image
    bool hasImage() const { return !image_.isNull(); }

    QSize sizeHint() const override { return {640, 360}; }

  protected:
    void paintEvent(QPaintEvent* event) override;

  private:
    QImage image_;
    std::vector<QPointF> corners_;
    bool corners_found_ = false;
    double grid_px_ = 0.0;
    QString message_;
};

// A deep copy of an 8-bit BGR or grey cv::Mat as a QImage in the painter's native format
// (32-bit RGB), so drawing it needs no conversion at every repaint.
QImage toQImage(const cv::Mat& image);

}  // namespace needlesteer::widgets
