#include "widgets/calibration/save_page.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "core/vision/calibration_file.h"
#include "widgets/calibration/calibration_wizard.h"

namespace needlesteer::widgets {

SavePage::SavePage(CalibrationWizard& wizard, const QString& default_file)
    : QWizardPage(&wizard), wizard_(wizard) {
    setTitle(tr("Save the calibration"));
    setSubTitle(tr("Finish saves the calibration file and puts it in force in the console."));
    file_ = new QLineEdit(default_file, this);
    file_->setObjectName(QStringLiteral("calibrationFile"));
    auto* browse = new QPushButton(tr("&Browse…"), this);
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString chosen = QFileDialog::getSaveFileName(
            this, tr("Save the calibration"), file_->text(), tr("Calibration (*.json)"));
        if (!chosen.isEmpty()) {
            file_->setText(chosen);
        }
    });
    auto* row = new QHBoxLayout;
    row->addWidget(file_, 1);
    row->addWidget(browse);
    summary_ = new QLabel(this);
    summary_->setWordWrap(true);
    error_ = new QLabel(this);
    error_->setObjectName(QStringLiteral("saveError"));
    error_->setWordWrap(true);
    error_->setStyleSheet(QStringLiteral("color: #e0604c;"));
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(row);
    layout->addWidget(summary_);
    layout->addWidget(error_);
    layout->addStretch(1);
}

void SavePage::initializePage() {
    const CalibrationDraft& d = wizard_.draft();
    QString text = tr("Camera %1, %2×%3 px; RMS error %4 mm; %5 px/mm.")
                       .arg(wizard_.rig().cameraId())
                       .arg(d.image_size.width)
                       .arg(d.image_size.height)
                       .arg(d.fit.rms_error_mm, 0, 'f', 3)
                       .arg(d.fit.px_per_mm, 0, 'f', 1);
    if (d.curvature) {
        text += tr(" Natural curvature κmax = %1 1/mm%2.")
                    .arg(d.curvature->kappa_max_per_mm, 0, 'g', 4)
                    .arg(d.apply_curvature ? tr(", used for the scenario") : tr(", recorded only"));
    } else {
        text += tr(" No curvature identified: the scenario keeps its κmax.");
    }
    summary_->setText(text);
    error_->clear();
}

void SavePage::setFile(const QString& file) {
    file_->setText(file);
}
QString SavePage::file() const {
    return file_->text();
}
QString SavePage::errorText() const {
    return error_->text();
}

bool SavePage::validatePage() {
    CalibrationDraft& d = wizard_.draft();
    if (!d.calibration) {
        error_->setText(
            tr("There is no accepted calibration to save: go back to the rectification."));
        return false;
    }
    const QString path = file_->text().trimmed();
    if (path.isEmpty()) {
        error_->setText(tr("Enter the file to save the calibration to."));
        return false;
    }
    vision::CameraCalibration calibration = *d.calibration;
    if (d.curvature) {
        calibration.curvature = vision::IdentifiedCurvature{
            d.curvature->kappa_max_per_mm, d.curvature->std_per_mm, d.curvature->used};
    }
    QDir().mkpath(QFileInfo(path).absolutePath());
    try {
        vision::saveCalibration(calibration, path.toStdString());
    } catch (const std::exception& e) {
        error_->setText(tr("Not saved: %1").arg(QString::fromStdString(e.what())));
        return false;
    }
    d.calibration = calibration;
    return true;
}

}  // namespace needlesteer::widgets
