#pragma once

#include <QWizardPage>

class QDoubleSpinBox;
class QLabel;

namespace needlesteer::widgets {

class CalibrationWizard;
class FramePreview;

// Step 2: the metric rectification of section VI-A from the captured views: the
// homography from image pixels to plane millimetres, the camera's resolution by least
// squares, the reprojection RMS error in millimetres, and a rectified preview of the last
// view with a 10 mm grid. A calibration refused by the fit (too few corners, degenerate
// geometry, RMS above the limit) cannot be taken further; the reason says what to change.
class RectificationPage : public QWizardPage {
    Q_OBJECT

  public:
    explicit RectificationPage(CalibrationWizard& wizard);

    void initializePage() override;
    bool isComplete() const override;

    QString resultText() const;

  private:
    void recompute();

    CalibrationWizard& wizard_;
    QDoubleSpinBox* px_per_mm_ = nullptr;
    QDoubleSpinBox* max_rms_ = nullptr;
    QLabel* result_ = nullptr;
    FramePreview* preview_ = nullptr;
};

}  // namespace needlesteer::widgets
