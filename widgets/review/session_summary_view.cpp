#include "widgets/review/session_summary_view.h"

#include <QFormLayout>

namespace needlesteer::review {

SessionSummaryView::SessionSummaryView(const SessionInfo& info, const SessionSummary& s,
                                       const std::vector<std::string>& warnings, QWidget* parent)
    : QWidget(parent) {
    auto* form = new QFormLayout(this);
    form->setContentsMargins(4, 4, 4, 4);
    const auto row = [&](const QString& name, const QString& value) {
        auto* label = new QLabel(value);
        label->setTextInteractionFlags(Qt::TextSelectableByMouse);
        label->setWordWrap(true);
        form->addRow(name + ":", label);
        text_ += name + ": " + value + "\n";
    };
    row(tr("state"), QString::fromLatin1(toString(s.state)));
    row(tr("scenario"), QString::fromStdString(info.scenario_name));
    row(tr("recorded"), QString::fromStdString(info.created_utc + " by " + info.source +
                                               ", needlesteer " + info.software_version));
    row(tr("duration"), QStringLiteral("%1 s").arg(s.duration_s, 0, 'f', 1));
    row(tr("final error"), s.final_error_mm
                               ? QStringLiteral("%1 mm").arg(*s.final_error_mm, 0, 'f', 2)
                               : tr("not recorded"));
    row(tr("insertion depth"), s.final_depth_mm
                                   ? QStringLiteral("%1 mm").arg(*s.final_depth_mm, 0, 'f', 1)
                                   : tr("no telemetry"));
    row(tr("updates"),
        QStringLiteral("%1 (%2 by the operator)").arg(s.updates).arg(s.operator_updates));
    row(tr("replans"), QString::number(s.replans));
    row(tr("faults"), QString::number(s.faults));
    row(tr("recorded"), QStringLiteral("%1 samples, %2 frames, %3 events")
                            .arg(s.telemetry_samples)
                            .arg(s.frames)
                            .arg(s.events));
    row(tr("dropped"), QStringLiteral("%1 samples, %2 frames, %3 events")
                           .arg(s.telemetry_dropped)
                           .arg(s.frames_dropped)
                           .arg(s.events_dropped));
    for (const std::string& w : warnings) {
        row(tr("warning"), QString::fromStdString(w));
    }
}

}  // namespace needlesteer::review
