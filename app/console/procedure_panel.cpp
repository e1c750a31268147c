#include "app/console/procedure_panel.h"

#include <cmath>

#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QVBoxLayout>
#include <QVariant>

#include "core/common/angles.h"

namespace needlesteer::console {

namespace {

QString phaseTitle(RunPhase phase) {
    switch (phase) {
        case RunPhase::Editing:
            return QObject::tr("SET UP");
        case RunPhase::Planning:
            return QObject::tr("PLANNING");
        case RunPhase::Planned:
            return QObject::tr("READY");
        case RunPhase::Inserting:
            return QObject::tr("INSERTING");
        case RunPhase::Paused:
            return QObject::tr("PAUSED");
        case RunPhase::Stopped:
            return QObject::tr("STOPPED");
        case RunPhase::Faulted:
            return QObject::tr("FAULT");
        case RunPhase::Done:
            return QObject::tr("DONE");
    }
    return {};
}

QString phaseColour(RunPhase phase) {
    switch (phase) {
        case RunPhase::Planned:
            return QStringLiteral("#2e7d32");
        case RunPhase::Inserting:
            return QStringLiteral("#1565c0");
        case RunPhase::Paused:
            return QStringLiteral("#8d6e00");
        case RunPhase::Stopped:
        case RunPhase::Faulted:
            return QStringLiteral("#b71c1c");
        case RunPhase::Done:
            return QStringLiteral("#00695c");
        default:
            return QStringLiteral("#37474f");
    }
}

QString number(double v, int decimals) {
    return QString::number(v, 'f', decimals);
}

}  // namespace

ProcedurePanel::ProcedurePanel(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(8, 8, 8, 8);
    layout->setSpacing(8);

    phase_ = new QLabel(this);
    phase_->setProperty("role", QStringLiteral("state"));
    phase_->setAlignment(Qt::AlignCenter);
    phase_->setObjectName(QStringLiteral("phaseLabel"));
    detail_ = new QLabel(this);
    detail_->setWordWrap(true);
    detail_->setObjectName(QStringLiteral("phaseDetail"));
    layout->addWidget(phase_);
    layout->addWidget(detail_);

    auto* insertion = new QGroupBox(tr("Insertion"), this);
    auto* g1 = new QGridLayout(insertion);
    addRow(g1, QStringLiteral("fsm"), tr("Duty-cycle state"));
    addRow(g1, QStringLiteral("depth"), tr("Insertion depth"));
    addRow(g1, QStringLiteral("dc"), tr("DC reference"));
    addRow(g1, QStringLiteral("omega"), tr("Spin ω"));
    addRow(g1, QStringLiteral("nu"), tr("Insertion ν"));
    addRow(g1, QStringLiteral("distance"), tr("Distance to target"));
    addRow(g1, QStringLiteral("counts"), tr("Replans / tip updates"));
    layout->addWidget(insertion);

    auto* plan = new QGroupBox(tr("Plan"), this);
    auto* g2 = new QGridLayout(plan);
    addRow(g2, QStringLiteral("plan"), tr("Path"));
    addRow(g2, QStringLiteral("kappa"), tr("κ_max planned with"));
    layout->addWidget(plan);

    auto* loop = new QGroupBox(tr("Control loop"), this);
    auto* g3 = new QGridLayout(loop);
    addRow(g3, QStringLiteral("rate"), tr("Rate"));
    addRow(g3, QStringLiteral("jitter"), tr("Wake-up late p99 / max"));
    addRow(g3, QStringLiteral("work"), tr("Cycle work p99"));
    addRow(g3, QStringLiteral("gui"), tr("View render median / GUI latency p99"));
    addRow(g3, QStringLiteral("link"), tr("Link to the controller"));
    addRow(g3, QStringLiteral("slicer"), tr("3D Slicer"));
    layout->addWidget(loop);

    auto* camera = new QGroupBox(tr("Camera"), this);
    auto* g4 = new QGridLayout(camera);
    addRow(g4, QStringLiteral("camera"), tr("Source"));
    addRow(g4, QStringLiteral("camera_rate"), tr("Rate / processing"));
    addRow(g4, QStringLiteral("tracking"), tr("Tip tracking"));
    layout->addWidget(camera);
    layout->addStretch(1);

    setPhase(RunPhase::Editing, QString());
    setCounts(0, 0);
    setPlanSummary(tr("none yet"));
    clearTelemetry();
}

QLabel* ProcedurePanel::addRow(QGridLayout* grid, const QString& name, const QString& caption) {
    const int row = grid->rowCount();
    auto* c = new QLabel(caption, this);
    c->setProperty("role", QStringLiteral("caption"));
    c->setWordWrap(true);  // a long caption takes two lines, the value keeps its width
    auto* v = new QLabel(QStringLiteral("—"), this);
    v->setProperty("role", QStringLiteral("value"));
    v->setObjectName(name);
    v->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    v->setTextInteractionFlags(Qt::TextSelectableByMouse);
    grid->addWidget(c, row, 0);
    grid->addWidget(v, row, 1);
    grid->setColumnStretch(1, 1);
    return v;
}

QString ProcedurePanel::valueText(const QString& name) const {
    if (name == QLatin1String("phase")) {
        return phase_->text();
    }
    if (const auto* label = findChild<QLabel*>(name)) {
        return label->text();
    }
    return {};
}

void ProcedurePanel::setPhase(RunPhase phase, const QString& detail) {
    phase_->setText(phaseTitle(phase));
    phase_->setStyleSheet(QStringLiteral("background:%1; color:white;").arg(phaseColour(phase)));
    detail_->setText(detail);
}

void ProcedurePanel::setTelemetry(const TelemetrySample& s, double max_depth_mm) {
    findChild<QLabel*>(QStringLiteral("fsm"))->setText(QString::fromLatin1(toString(s.fsm_state)));
    findChild<QLabel*>(QStringLiteral("depth"))
        ->setText(tr("%1 / %2 mm").arg(number(s.insertion_depth_mm, 1), number(max_depth_mm, 0)));
    findChild<QLabel*>(QStringLiteral("dc"))
        ->setText(tr("%1 %  %2")
                      .arg(number(s.dc_reference * 100.0, 1),
                           s.direction >= 0 ? tr("(bevel +)") : tr("(bevel −)")));
    findChild<QLabel*>(QStringLiteral("omega"))
        ->setText(tr("%1 deg/s").arg(number(radToDeg(s.omega_rad_s), 0)));
    findChild<QLabel*>(QStringLiteral("nu"))->setText(tr("%1 mm/s").arg(number(s.nu_mm_s, 2)));
}

void ProcedurePanel::setDistanceToTarget(std::optional<double> distance_mm) {
    findChild<QLabel*>(QStringLiteral("distance"))
        ->setText(distance_mm ? tr("%1 mm").arg(number(*distance_mm, 1)) : QStringLiteral("—"));
}

void ProcedurePanel::setCounts(int replans, int tip_updates) {
    findChild<QLabel*>(QStringLiteral("counts"))
        ->setText(QStringLiteral("%1 / %2").arg(replans).arg(tip_updates));
}

void ProcedurePanel::setLoopStatistics(const TelemetryLoopStats& stats, double nominal_rate_hz) {
    if (stats.cycles < 2) {
        findChild<QLabel*>(QStringLiteral("rate"))
            ->setText(tr("— (nominal %1 Hz)").arg(nominal_rate_hz, 0, 'f', 0));
        findChild<QLabel*>(QStringLiteral("jitter"))->setText(QStringLiteral("—"));
        findChild<QLabel*>(QStringLiteral("work"))->setText(QStringLiteral("—"));
        return;
    }
    findChild<QLabel*>(QStringLiteral("rate"))->setText(tr("%1 Hz").arg(number(stats.rate_hz, 0)));
    findChild<QLabel*>(QStringLiteral("jitter"))
        ->setText(
            tr("%1 / %2 µs")
                .arg(number(stats.wake_latency_p99_us, 0), number(stats.wake_latency_max_us, 0)));
    findChild<QLabel*>(QStringLiteral("work"))
        ->setText(tr("%1 µs").arg(number(stats.cycle_work_p99_us, 1)));
}

void ProcedurePanel::setCurvature(double identified_per_mm, double ratio) {
    const QString kappa = QString::number(identified_per_mm * ratio, 'g', 3);
    findChild<QLabel*>(QStringLiteral("kappa"))
        ->setText(
            ratio == 1.0
                ? tr("%1 /mm (identified)").arg(kappa)
                : tr("%1 /mm (%2 % of identified, fitted)").arg(kappa, number(ratio * 100.0, 0)));
}

void ProcedurePanel::setPlanSummary(const QString& summary) {
    findChild<QLabel*>(QStringLiteral("plan"))->setText(summary);
}

void ProcedurePanel::setDiagnostics(double render_ms, double gui_latency_p99_ms) {
    findChild<QLabel*>(QStringLiteral("gui"))
        ->setText(tr("%1 / %2 ms").arg(number(render_ms, 1), number(gui_latency_p99_ms, 1)));
}

void ProcedurePanel::setSlicer(const QString& text) {
    findChild<QLabel*>(QStringLiteral("slicer"))->setText(text);
}

void ProcedurePanel::setLink(const QString& text) {
    findChild<QLabel*>(QStringLiteral("link"))->setText(text);
}

void ProcedurePanel::setCamera(const QString& source) {
    findChild<QLabel*>(QStringLiteral("camera"))->setText(source);
}

void ProcedurePanel::setCameraRate(double fps, double processing_ms) {
    findChild<QLabel*>(QStringLiteral("camera_rate"))
        ->setText(tr("%1 fps / %2 ms").arg(number(fps, 1), number(processing_ms, 1)));
}

void ProcedurePanel::setTracking(const QString& state) {
    findChild<QLabel*>(QStringLiteral("tracking"))->setText(state);
}

void ProcedurePanel::clearTelemetry() {
    for (const char* name : {"fsm", "depth", "dc", "omega", "nu", "distance"}) {
        findChild<QLabel*>(QString::fromLatin1(name))->setText(QStringLiteral("—"));
    }
    setLoopStatistics(TelemetryLoopStats{}, 1000.0);
}

}  // namespace needlesteer::console
