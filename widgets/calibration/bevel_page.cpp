#include "widgets/calibration/bevel_page.h"

#include <cmath>

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPointer>
#include <QPushButton>
#include <QRegularExpression>
#include <QTableWidget>
#include <QVBoxLayout>

#include "widgets/calibration/bevel_plot.h"
#include "widgets/calibration/calibration_wizard.h"

namespace needlesteer::widgets {
namespace {

// "a, b, c" (commas and/or spaces) into numbers; empty when any is not a finite number.
std::vector<double> parseOffsets(const QString& text) {
    std::vector<double> out;
    for (const QString& item : text.split(QRegularExpression(QStringLiteral("[,;\\s]+")))) {
        if (item.isEmpty()) {
            continue;
        }
        bool ok = false;
        const double v = item.toDouble(&ok);
        if (!ok || !std::isfinite(v)) {
            return {};
        }
        out.push_back(v);
    }
    return out;
}

}  // namespace

BevelPage::BevelPage(CalibrationWizard& wizard) : QWizardPage(&wizard), wizard_(wizard) {
    setTitle(tr("Bevel alignment"));
    setSubTitle(
        tr("Pure insertions at a few holder roll offsets θ: the camera sees κ cos(θ + φ), "
           "φ being the bevel's roll in the holder. Optional."));
    offsets_ = new QLineEdit(QStringLiteral("-30, -15, 0, 15, 30"), this);
    offsets_->setObjectName(QStringLiteral("bevelOffsets"));
    offsets_->setMaximumWidth(260);
    depth_ = new QDoubleSpinBox(this);
    depth_->setRange(20.0, 250.0);
    depth_->setValue(100.0);
    depth_->setSuffix(tr(" mm"));
    depth_->setMaximumWidth(160);
    auto* form = new QFormLayout;
    form->addRow(tr("Roll offsets θ (deg)"), offsets_);
    form->addRow(tr("Depth of each"), depth_);
    run_ = new QPushButton(tr("Run the &rolled insertions"), this);
    run_->setObjectName(QStringLiteral("runBevelInsertions"));
    connect(run_, &QPushButton::clicked, this, &BevelPage::runInsertions);
    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("bevelStatus"));
    status_->setWordWrap(true);
    plot_ = new BevelPlot(this);
    table_ = new QTableWidget(0, 5, this);
    table_->setHorizontalHeaderLabels({tr("θ (deg)"), tr("κ seen (1/mm)"), tr("κ in plane (1/mm)"),
                                       tr("κ cos(θ + φ) (1/mm)"), tr("Arc fit")});
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->verticalHeader()->setVisible(false);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setMaximumHeight(200);
    apply_ = new QCheckBox(tr("Store −φ as the rig's needle roll (needle.bevel_roll_deg)"), this);
    apply_->setObjectName(QStringLiteral("applyBevelRoll"));
    apply_->setChecked(true);
    apply_->setEnabled(false);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(run_);
    layout->addWidget(status_);
    layout->addWidget(plot_, 1);
    layout->addWidget(table_);
    layout->addWidget(apply_);
}

void BevelPage::initializePage() {
    const QString unavailable = wizard_.rig().pureInsertionsUnavailable();
    run_->setEnabled(unavailable.isEmpty());
    if (!unavailable.isEmpty()) {
        status_->setText(unavailable +
                         tr(" For the bevel alignment: record one pure insertion per holder roll "
                            "offset and run needlesteer align-bevel --run OFFSET_DEG:FILE.csv "
                            "... --write-rig RIG.json."));
    } else if (!wizard_.draft().bevel) {
        status_->setText(tr("Clear the phantom's path, then run the insertions."));
    }
}

void BevelPage::setOffsets(const QString& text) {
    offsets_->setText(text);
}

void BevelPage::runInsertions() {
    if (running_ || !wizard_.draft().calibration) {
        return;
    }
    const std::vector<double> offsets = parseOffsets(offsets_->text());
    if (offsets.empty()) {
        status_->setText(
            tr("The roll offsets are not a list of numbers (e.g. -20, -10, 0, 10, "
               "20)."));
        return;
    }
    running_ = true;
    run_->setEnabled(false);
    table_->setRowCount(0);
    plot_->clear();
    status_->setText(tr("Running %1 pure insertion(s) at roll offsets…").arg(offsets.size()));
    emit completeChanged();
    QPointer<BevelPage> self(this);
    wizard_.rig().runRolledPureInsertions(
        offsets, depth_->value(), *wizard_.draft().calibration,
        [self, offsets](const std::vector<std::vector<Eigen::Vector2d>>& trajectories,
                        const QString& error) {
            if (self) {
                self->showResult(offsets, trajectories, error);
            }
        });
}

void BevelPage::showResult(const std::vector<double>& offsets,
                           const std::vector<std::vector<Eigen::Vector2d>>& trajectories,
                           const QString& error) {
    running_ = false;
    run_->setEnabled(true);
    CalibrationDraft& d = wizard_.draft();
    d.bevel.reset();
    apply_->setEnabled(false);
    if (!error.isEmpty()) {
        status_->setText(tr("The insertions failed: %1").arg(error));
        emit completeChanged();
        return;
    }
    vision::BevelAlignmentRuns runs;
    try {
        runs = vision::alignBevelFromTrajectories(offsets, trajectories);
    } catch (const std::exception& e) {
        status_->setText(tr("No alignment: %1").arg(QString::fromStdString(e.what())));
        emit completeChanged();
        return;
    }
    const vision::BevelAlignment& f = runs.alignment;
    for (std::size_t i = 0; i < runs.arcs.size(); ++i) {
        const int row = table_->rowCount();
        table_->insertRow(row);
        table_->setItem(row, 0, new QTableWidgetItem(QString::number(offsets[i], 'f', 1)));
        table_->setItem(
            row, 1,
            new QTableWidgetItem(QString::number(std::abs(runs.arcs[i].kappa_per_mm), 'f', 6)));
        table_->setItem(
            row, 2,
            new QTableWidgetItem(QString::number(std::abs(runs.in_plane[i].kappa_per_mm), 'f', 6)));
        table_->setItem(row, 3,
                        new QTableWidgetItem(QString::number(f.seenKappaAt(offsets[i]), 'f', 6)));
        table_->setItem(
            row, 4,
            new QTableWidgetItem(
                runs.arcs[i].poor ? tr("poor: %1").arg(QString::fromStdString(runs.arcs[i].flag))
                                  : tr("rms %1 mm").arg(runs.arcs[i].rms_residual_mm, 0, 'f', 3)));
    }
    plot_->setData(runs.in_plane, f);
    if (!f.valid) {
        status_->setText(
            tr("Refused: %1. Run the insertions again.").arg(QString::fromStdString(f.reason)));
    } else {
        status_->setText(tr("The bevel is rolled φ = %1 ± %2° in the holder (κ = %3 1/mm, RMS "
                            "residual %4 %): the correction −φ = %5° is stored with the "
                            "calibration.")
                             .arg(f.misalignment_deg, 0, 'f', 2)
                             .arg(f.misalignment_sigma_deg, 0, 'f', 2)
                             .arg(f.kappa_per_mm, 0, 'g', 4)
                             .arg(100.0 * f.rms_residual_per_mm / f.kappa_per_mm, 0, 'f', 2)
                             .arg(f.correction_deg, 0, 'f', 2));
        d.bevel = f;
        apply_->setEnabled(true);
    }
    emit completeChanged();
}

bool BevelPage::isComplete() const {
    return !running_;
}

bool BevelPage::validatePage() {
    wizard_.draft().apply_bevel = apply_->isChecked() && wizard_.draft().bevel.has_value();
    return true;
}

QString BevelPage::resultText() const {
    return status_->text();
}

}  // namespace needlesteer::widgets
