#pragma once

#include <QFutureWatcher>
#include <QWizardPage>
#include <opencv2/core.hpp>

#include "core/vision/chessboard.h"

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QPushButton;
class QSpinBox;

namespace needlesteer::widgets {

class CalibrationWizard;
class FramePreview;

// Step 1: the chessboard in the phantom plane. The operator enters the board (inner
// corners, square size) and where its first inner corner lies in the plane frame, sees the
// live image, and captures one or more views; each capture is searched for the board at
// once and refused with the detector's reason when it is not found. Views may move the
// board within the plane to cover more of the image.
class BoardPage : public QWizardPage {
    Q_OBJECT

  public:
    explicit BoardPage(CalibrationWizard& wizard);

    void initializePage() override;
    void cleanupPage() override;
    bool isComplete() const override;
    bool validatePage() override;

    // Captures the latest frame as a view: the board is searched for off the GUI thread
    // (up to a second or two when it is not in view) and captureFinished() tells whether it
    // was found; a view without the board is refused with the detector's reason. False when
    // no search was started (no frame yet, or a search is still running).
    bool captureView();
    bool capturing() const { return watcher_.isRunning(); }
    void removeView();
    void setShowChessboard(bool shown);
    int viewCount() const;
    QString lastMessage() const;

  signals:
    void captureFinished(bool captured);

  private:
    void onDetected();
    void onLiveFrame();
    void readSpec();

    CalibrationWizard& wizard_;
    QSpinBox* cols_ = nullptr;
    QSpinBox* rows_ = nullptr;
    QDoubleSpinBox* square_ = nullptr;
    QDoubleSpinBox* origin_x_ = nullptr;
    QDoubleSpinBox* origin_y_ = nullptr;
    QCheckBox* show_board_ = nullptr;
    FramePreview* preview_ = nullptr;
    QListWidget* views_ = nullptr;
    QPushButton* capture_ = nullptr;
    QPushButton* remove_ = nullptr;
    QLabel* message_ = nullptr;
    QFutureWatcher<vision::ChessboardDetection> watcher_;
    cv::Mat capturing_frame_;
    qint64 hold_until_ms_ = 0;
};

}  // namespace needlesteer::widgets
