#include "widgets/plots/procedure_plots.h"

#include <cmath>

#include <QVBoxLayout>

#include "core/common/angles.h"

namespace needlesteer::widgets {

DutyCyclePlot::DutyCyclePlot(QWidget* parent)
    // No chart title: the dock that holds the plot already names it, and a short bottom
    // dock needs the height for the curves.
    : StripChart(QString(), tr("DC (%)"), parent) {
    addSeries(tr("DC reference"), QColor(0x29, 0xb6, 0xf6), Axis::Left);
    addSeries(tr("ω"), QColor(0xff, 0xb7, 0x4d), Axis::Right);
    setRightAxis(tr("ω (deg/s)"));
    setLabelFormat(Axis::Left, QStringLiteral("%.0f"));
    setLabelFormat(Axis::Right, QStringLiteral("%.0f"));
    setTimeAxisText(true, false);
    setFixedRange(Axis::Left, 0.0, 105.0);
    setOmegaRef(360.0);
}

void DutyCyclePlot::setOmegaRef(double omega_ref_deg_s) {
    setFixedRange(Axis::Right, 0.0, std::max(1.0, omega_ref_deg_s) * 1.05);
}

void DutyCyclePlot::addTelemetry(const TelemetrySample& sample) {
    add(kDutyCycle, sample.t_s, sample.dc_reference * 100.0);
    add(kOmega, sample.t_s, std::abs(radToDeg(sample.omega_rad_s)));
}

void DutyCyclePlot::addCorrection(double t_s) {
    addMarker(t_s, tr("tip correction"));
}

InsertionErrorPlots::InsertionErrorPlots(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    // Short axis titles: a vertical title longer than the strip is elided to "...".
    const QString titles[4] = {tr("β (°)"), tr("x (mm)"), tr("y (mm)"), tr("ν (mm/s)")};
    const QColor colours[4] = {QColor(0xce, 0x93, 0xd8), QColor(0x81, 0xc7, 0x84),
                               QColor(0x4f, 0xc3, 0xf7), QColor(0xff, 0xd5, 0x4f)};
    const double spans[4] = {0.2, 0.2, 0.2, 0.2};
    for (std::size_t i = 0; i < strips_.size(); ++i) {
        strips_[i] = new StripChart(QString(), titles[i], this);
        strips_[i]->addSeries(titles[i], colours[i]);
        strips_[i]->setMinimumSpan(StripChart::Axis::Left, spans[i]);
        strips_[i]->chart()->legend()->hide();
        strips_[i]->setMinimumHeight(90);
        strips_[i]->setLabelFormat(StripChart::Axis::Left, QStringLiteral("%.2f"));
        const bool last = i + 1 == strips_.size();
        strips_[i]->setTimeAxisText(last, false);
        layout->addWidget(strips_[i]);
    }
}

void InsertionErrorPlots::addTelemetry(const TelemetrySample& sample) {
    // task_error = [beta (rad), x (m), y (m), nu (m/s)]: shown in deg, mm, mm, mm/s.
    strips_[0]->add(0, sample.t_s, radToDeg(sample.task_error[0]));
    strips_[1]->add(0, sample.t_s, sample.task_error[1] * 1000.0);
    strips_[2]->add(0, sample.t_s, sample.task_error[2] * 1000.0);
    strips_[3]->add(0, sample.t_s, sample.task_error[3] * 1000.0);
}

void InsertionErrorPlots::refresh() {
    for (StripChart* s : strips_) {
        s->refresh();
    }
}

void InsertionErrorPlots::clear() {
    for (StripChart* s : strips_) {
        s->clear();
    }
}

}  // namespace needlesteer::widgets
