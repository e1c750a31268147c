#include "widgets/calibration/curvature_page.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPointer>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include "widgets/calibration/calibration_wizard.h"

namespace needlesteer::widgets {

CurvaturePage::CurvaturePage(CalibrationWizard& wizard) : QWizardPage(&wizard), wizard_(wizard) {
    setTitle(tr("Natural curvature of the needle"));
    setSubTitle(
        tr("Pure insertions (no spinning) follow the needle's natural curvature; a circle "
           "fitted to each tracked tip trajectory gives kappa_max. Optional: skip to keep "
           "the scenario's value."));
    count_ = new QSpinBox(this);
    count_->setRange(1, 20);
    count_->setValue(5);
    depth_ = new QDoubleSpinBox(this);
    depth_->setRange(20.0, 250.0);
    depth_->setValue(100.0);
    depth_->setSuffix(tr(" mm"));
    count_->setMaximumWidth(160);
    depth_->setMaximumWidth(160);
    auto* form = new QFormLayout;
    form->addRow(tr("Pure insertions"), count_);
    form->addRow(tr("Depth of each"), depth_);
    run_ = new QPushButton(tr("Run the &insertions"), this);
    run_->setObjectName(QStringLiteral("runInsertions"));
    connect(run_, &QPushButton::clicked, this, &CurvaturePage::runInsertions);
    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("curvatureStatus"));
    status_->setWordWrap(true);
    table_ = new QTableWidget(0, 4, this);
    table_->setHorizontalHeaderLabels(
        {tr("Insertion"), tr("κ (1/mm)"), tr("RMS residual (mm)"), tr("Fit")});
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->verticalHeader()->setVisible(false);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    apply_ = new QCheckBox(tr("Use the identified κmax for the scenario"), this);
    apply_->setChecked(true);
    apply_->setEnabled(false);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(run_);
    layout->addWidget(status_);
    layout->addWidget(table_, 1);
    layout->addWidget(apply_);
}

void CurvaturePage::initializePage() {
    const QString unavailable = wizard_.rig().pureInsertionsUnavailable();
    run_->setEnabled(unavailable.isEmpty());
    if (!unavailable.isEmpty()) {
        status_->setText(unavailable);
    } else if (!wizard_.draft().curvature) {
        status_->setText(tr("Clear the phantom's path, then run the insertions."));
    }
}

void CurvaturePage::runInsertions() {
    if (running_ || !wizard_.draft().calibration) {
        return;
    }
    running_ = true;
    run_->setEnabled(false);
    table_->setRowCount(0);
    status_->setText(tr("Running %1 pure insertion(s)…").arg(count_->value()));
    emit completeChanged();
    QPointer<CurvaturePage> self(this);
    wizard_.rig().runPureInsertions(
        count_->value(), depth_->value(), *wizard_.draft().calibration,
        [self](const std::vector<std::vector<Eigen::Vector2d>>& trajectories,
               const QString& error) {
            if (self) {
                self->showResult(trajectories, error);
            }
        });
}

void CurvaturePage::showResult(const std::vector<std::vector<Eigen::Vector2d>>& trajectories,
                               const QString& error) {
    running_ = false;
    run_->setEnabled(true);
    CalibrationDraft& d = wizard_.draft();
    d.curvature.reset();
    if (!error.isEmpty()) {
        status_->setText(tr("The insertions failed: %1").arg(error));
        emit completeChanged();
        return;
    }
    try {
        d.curvature = vision::identifyCurvature(trajectories);
    } catch (const vision::InvalidTrajectory& e) {
        status_->setText(tr("Insertion %1 cannot be fitted: %2 (the tracker followed too little of "
                            "it; check the lighting and the calibration).")
                             .arg(e.index() + 1)
                             .arg(QString::fromStdString(e.what())));
        emit completeChanged();
        return;
    }
    const vision::CurvatureIdentification& c = *d.curvature;
    for (std::size_t i = 0; i < c.insertions.size(); ++i) {
        const vision::InsertionArcFit& f = c.insertions[i];
        const int row = table_->rowCount();
        table_->insertRow(row);
        table_->setItem(row, 0, new QTableWidgetItem(QString::number(i + 1)));
        table_->setItem(row, 1, new QTableWidgetItem(QString::number(f.kappa_per_mm, 'g', 4)));
        table_->setItem(row, 2, new QTableWidgetItem(QString::number(f.rms_residual_mm, 'f', 3)));
        table_->setItem(
            row, 3,
            new QTableWidgetItem(f.poor ? tr("poor: %1").arg(QString::fromStdString(f.flag))
                                        : tr("good")));
    }
    if (!c.valid) {
        status_->setText(tr("No trustworthy fit: %1. Run the insertions again.")
                             .arg(QString::fromStdString(c.reason)));
        d.curvature.reset();
    } else {
        status_->setText(tr("κmax = %1 ± %2 1/mm (radius %3 mm) from %4 of %5 insertion(s).")
                             .arg(c.kappa_max_per_mm, 0, 'g', 4)
                             .arg(c.std_per_mm, 0, 'g', 2)
                             .arg(1.0 / c.kappa_max_per_mm, 0, 'f', 0)
                             .arg(c.used)
                             .arg(c.insertions.size()));
    }
    apply_->setEnabled(d.curvature.has_value());
    emit completeChanged();
}

bool CurvaturePage::isComplete() const {
    return !running_;
}

bool CurvaturePage::validatePage() {
    wizard_.draft().apply_curvature = apply_->isChecked() && wizard_.draft().curvature.has_value();
    return true;
}

QString CurvaturePage::resultText() const {
    return status_->text();
}

}  // namespace needlesteer::widgets
