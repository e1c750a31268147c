#include "widgets/calibration/calibration_wizard.h"

#include "widgets/calibration/bevel_page.h"
#include "widgets/calibration/board_page.h"
#include "widgets/calibration/curvature_page.h"
#include "widgets/calibration/rectification_page.h"
#include "widgets/calibration/save_page.h"
#include "widgets/common/console_style.h"

namespace needlesteer::widgets {

CalibrationWizard::CalibrationWizard(CalibrationRig& rig, const QString& default_file,
                                     QWidget* parent)
    : QWizard(parent), rig_(rig) {
    setObjectName(QStringLiteral("calibrationWizard"));
    setWindowTitle(tr("Calibrate the camera"));
    // The console's own look (a dark palette), not the platform's light wizard: the
    // classic style has no white banner, and the palette and style sheet are the console's.
    setWizardStyle(QWizard::ClassicStyle);
    setPalette(consolePalette());
    setStyleSheet(consoleStyleSheet());
    setOption(QWizard::NoBackButtonOnStartPage);
    board_page_ = new BoardPage(*this);
    rectification_page_ = new RectificationPage(*this);
    curvature_page_ = new CurvaturePage(*this);
    bevel_page_ = new BevelPage(*this);
    save_page_ = new SavePage(*this, default_file);
    setPage(kBoardPage, board_page_);
    setPage(kRectificationPage, rectification_page_);
    setPage(kCurvaturePage, curvature_page_);
    setPage(kBevelPage, bevel_page_);
    setPage(kSavePage, save_page_);
    resize(1100, 860);
}

CalibrationWizard::~CalibrationWizard() = default;

void CalibrationWizard::setLiveFrame(const cv::Mat& frame) {
    latest_frame_ = frame;
    emit liveFrame(frame);
}

void CalibrationWizard::done(int result) {
    rig_.setLiveFramesWanted(false);
    rig_.showChessboard(false);
    if (result == QDialog::Accepted && draft_.calibration) {
        std::optional<double> kappa;
        if (draft_.apply_curvature && draft_.curvature) {
            kappa = draft_.curvature->kappa_max_per_mm;
        }
        emit calibrationSaved(save_page_->file(), *draft_.calibration, kappa);
        if (draft_.apply_bevel && draft_.bevel) {
            emit bevelRollCorrected(draft_.bevel->correction_deg);
        }
    }
    QWizard::done(result);
}

}  // namespace needlesteer::widgets
