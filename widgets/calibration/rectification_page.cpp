#include "widgets/calibration/rectification_page.h"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QVBoxLayout>

#include "core/vision/plane_rectification.h"
#include "widgets/calibration/calibration_wizard.h"
#include "widgets/calibration/frame_preview.h"

namespace needlesteer::widgets {

RectificationPage::RectificationPage(CalibrationWizard& wizard)
    : QWizardPage(&wizard), wizard_(wizard) {
    setTitle(tr("Metric rectification"));
    setSubTitle(
        tr("The homography from the camera image to the phantom plane, in millimetres. "
           "Check the grid: its lines are 10 mm apart on the plane."));
    px_per_mm_ = new QDoubleSpinBox(this);
    px_per_mm_->setRange(0.0, 20.0);
    px_per_mm_->setDecimals(1);
    px_per_mm_->setSingleStep(0.5);
    px_per_mm_->setSpecialValueText(tr("the camera's own"));
    px_per_mm_->setSuffix(tr(" px/mm"));
    max_rms_ = new QDoubleSpinBox(this);
    max_rms_->setRange(0.01, 2.0);
    max_rms_->setDecimals(2);
    max_rms_->setSingleStep(0.05);
    max_rms_->setSuffix(tr(" mm"));
    px_per_mm_->setMaximumWidth(220);
    max_rms_->setMaximumWidth(220);
    auto* form = new QFormLayout;
    form->addRow(tr("Rectified image resolution"), px_per_mm_);
    form->addRow(tr("Refuse an RMS error above"), max_rms_);
    result_ = new QLabel(this);
    result_->setObjectName(QStringLiteral("rectificationResult"));
    result_->setWordWrap(true);
    result_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    preview_ = new FramePreview(this);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(result_);
    layout->addWidget(preview_, 1);
    for (QDoubleSpinBox* s : {px_per_mm_, max_rms_}) {
        connect(s, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
                [this] { recompute(); });
    }
}

void RectificationPage::initializePage() {
    const QSignalBlocker a(px_per_mm_), b(max_rms_);
    px_per_mm_->setValue(wizard_.draft().px_per_mm);
    max_rms_->setValue(wizard_.draft().max_rms_mm);
    recompute();
}

void RectificationPage::recompute() {
    CalibrationDraft& d = wizard_.draft();
    d.px_per_mm = px_per_mm_->value();
    d.max_rms_mm = max_rms_->value();
    vision::PlaneCalibrationOptions options;
    options.board_origin_mm = d.board.origin_mm;
    options.max_rms_mm = d.max_rms_mm;
    options.px_per_mm = d.px_per_mm;
    options.rectified_size_mm = wizard_.rig().rectifiedAreaMm();
    d.fit = vision::calibratePlane(d.views, d.board.spec, d.image_size, options);
    d.calibration.reset();
    if (!d.fit.accepted()) {
        result_->setText(
            tr("<b style='color:#e0604c'>Refused (%1):</b> %2. Capture more or better "
               "views (the whole board in view, not seen edge-on), or check the board size.")
                .arg(QString::fromLatin1(vision::toString(d.fit.refusal)),
                     QString::fromStdString(d.fit.reason).toHtmlEscaped()));
        preview_->setImage(cv::Mat());
        preview_->setMessage(tr("No rectification."));
        emit completeChanged();
        return;
    }
    d.calibration = vision::calibrationFrom(d.fit, wizard_.rig().cameraId().toStdString(),
                                            d.image_size, d.board.spec, d.board.origin_mm);
    const Eigen::Matrix3d& h = d.fit.image_to_plane;
    QString matrix;
    for (int r = 0; r < 3; ++r) {
        matrix += QStringLiteral("[%1  %2  %3]<br>")
                      .arg(h(r, 0), 0, 'g', 6)
                      .arg(h(r, 1), 0, 'g', 6)
                      .arg(h(r, 2), 0, 'g', 6);
    }
    result_->setText(
        tr("<b style='color:#4cc38a'>Accepted.</b> Reprojection RMS error %1 mm over %2 "
           "view(s); camera resolution %3 mm/px; rectified at %4 px/mm over %5 × %6 mm."
           "<br><tt>%7</tt>")
            .arg(d.fit.rms_error_mm, 0, 'f', 3)
            .arg(d.fit.views_used)
            .arg(d.fit.resolution_mm_per_px, 0, 'f', 4)
            .arg(d.fit.px_per_mm, 0, 'f', 1)
            .arg(d.fit.rectified_size_mm.x(), 0, 'f', 0)
            .arg(d.fit.rectified_size_mm.y(), 0, 'f', 0)
            .arg(matrix));
    if (!d.last_view.empty()) {
        const vision::Rectifier rectifier(d.calibration->rectification());
        cv::Mat rectified;
        rectifier.rectify(d.last_view, rectified);
        preview_->setImage(rectified);
        preview_->setGrid(10.0 * d.fit.px_per_mm);
    }
    emit completeChanged();
}

bool RectificationPage::isComplete() const {
    return wizard_.draft().calibration.has_value();
}

QString RectificationPage::resultText() const {
    return result_->text();
}

}  // namespace needlesteer::widgets
