#pragma once

#include <optional>
#include <vector>

#include <QWizard>
#include <opencv2/core.hpp>

#include "core/vision/bevel_alignment.h"
#include "core/vision/camera_calibration.h"
#include "core/vision/curvature_identification.h"
#include "core/vision/plane_calibration.h"
#include "widgets/calibration/calibration_rig.h"

// The calibration wizard of the console (section VI-A, done inside the console instead of
// offline in Matlab): lay a chessboard in the phantom plane and capture views of it; the
// metric rectification homography, the resolution and the reprojection error are computed
// and judged; a series of pure insertions identifies the natural curvature kappa_max; pure
// insertions at a few holder roll offsets find the bevel's roll in the holder (section VI's
// bevel alignment); the result is saved as a calibration file (`needlesteer.calibration/1`)
// and put in force, the roll correction in the rig configuration.
namespace needlesteer::widgets {

class BoardPage;
class RectificationPage;
class CurvaturePage;
class BevelPage;
class SavePage;

// What the pages build up, page by page.
struct CalibrationDraft {
    BoardSetup board;
    cv::Size image_size{0, 0};
    std::vector<std::vector<cv::Point2f>> views;  // detected corners of each captured view
    cv::Mat last_view;                            // the last captured frame, for the preview
    double px_per_mm = 0.0;                       // 0: the camera's own
    double max_rms_mm = 0.5;
    vision::PlaneCalibration fit;
    std::optional<vision::CameraCalibration> calibration;  // once the fit is accepted
    std::optional<vision::CurvatureIdentification> curvature;
    bool apply_curvature = true;
    std::optional<vision::BevelAlignment> bevel;  // a valid alignment
    bool apply_bevel = true;
};

class CalibrationWizard : public QWizard {
    Q_OBJECT

  public:
    enum PageId { kBoardPage, kRectificationPage, kCurvaturePage, kBevelPage, kSavePage };

    // `rig` must outlive the wizard. `default_file` is where the calibration is saved unless
    // the operator picks another file.
    CalibrationWizard(CalibrationRig& rig, const QString& default_file, QWidget* parent = nullptr);
    ~CalibrationWizard() override;

    CalibrationRig& rig() { return rig_; }
    CalibrationDraft& draft() { return draft_; }
    const cv::Mat& latestFrame() const { return latest_frame_; }

    // The pages, for tests that walk the wizard.
    BoardPage* boardPage() const { return board_page_; }
    RectificationPage* rectificationPage() const { return rectification_page_; }
    CurvaturePage* curvaturePage() const { return curvature_page_; }
    BevelPage* bevelPage() const { return bevel_page_; }
    SavePage* savePage() const { return save_page_; }

  public slots:
    // A raw camera frame (8-bit BGR): shown live and captured on request.
    void setLiveFrame(const cv::Mat& frame);

  signals:
    void liveFrame(const cv::Mat& frame);
    // The calibration was saved to `file`; `curvature` is set when the operator chose to use
    // the identified kappa_max.
    void calibrationSaved(const QString& file,
                          const needlesteer::vision::CameraCalibration& calibration,
                          std::optional<double> kappa_max_per_mm);
    // With the calibration saved, the operator chose to store the bevel alignment's
    // correction -phi (deg, on top of the roll the insertions were made with).
    void bevelRollCorrected(double correction_deg);

  protected:
    void done(int result) override;

  private:
    CalibrationRig& rig_;
    CalibrationDraft draft_;
    cv::Mat latest_frame_;
    BoardPage* board_page_ = nullptr;
    RectificationPage* rectification_page_ = nullptr;
    CurvaturePage* curvature_page_ = nullptr;
    BevelPage* bevel_page_ = nullptr;
    SavePage* save_page_ = nullptr;
};

}  // namespace needlesteer::widgets
