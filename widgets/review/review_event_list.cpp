#include "widgets/review/review_event_list.h"

#include <QHBoxLayout>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include <nlohmann/json.hpp>

#include "core/common/angles.h"
#include "core/session/event_payloads.h"

namespace needlesteer::review {

namespace {

QString text(const nlohmann::json& j, const char* key) {
    if (j.is_object() && j.contains(key) && j[key].is_string()) {
        return QString::fromStdString(j[key].get<std::string>());
    }
    return {};
}

}  // namespace

QString describeEvent(const SessionEvent& event) {
    const QString kind = QString::fromLatin1(eventKindName(event.kind)).replace('_', ' ');
    const auto j = nlohmann::json::parse(event.payload_json, nullptr, false);
    QString detail;
    switch (event.kind) {
        case EventKind::Plan:
        case EventKind::Replan:
            if (const auto plan = parsePlanPayload(event.payload_json)) {
                detail = QStringLiteral("%1 arc(s)").arg(plan->arcs.size());
                if (!plan->reason.empty()) {
                    detail = QString::fromStdString(plan->reason) + ", " + detail;
                }
            }
            break;
        case EventKind::TipUpdate:
            if (const auto tip = parseTipUpdatePayload(event.payload_json)) {
                detail = QStringLiteral("%1 at (%2, %3) mm, %4 deg")
                             .arg(QString::fromStdString(tip->source))
                             .arg(tip->tip.position.x(), 0, 'f', 1)
                             .arg(tip->tip.position.y(), 0, 'f', 1)
                             .arg(radToDeg(tip->tip.angle_rad), 0, 'f', 1);
            }
            break;
        case EventKind::Fault:
            detail = text(j, "message");
            break;
        case EventKind::Log:
            detail = text(j, "level") + ": " + text(j, "message");
            break;
        case EventKind::Click:
        case EventKind::ToolEdit:
            detail = text(j, "tool") + " " + text(j, "action");
            break;
        default:
            detail = text(j, "reason");
            break;
    }
    // The console's clicks, edits and log lines from before the insertion (kept for it).
    if (j.is_object() && j.contains("before_start_s") && j["before_start_s"].is_number()) {
        detail += QStringLiteral(" (%1 s before the start)")
                      .arg(j["before_start_s"].get<double>(), 0, 'f', 1);
    }
    QString line = QStringLiteral("%1 s  %2").arg(event.t_s, 9, 'f', 3).arg(kind);
    if (!detail.isEmpty()) {
        line += QStringLiteral(": ") + detail;
    }
    return line;
}

bool ReviewEventList::isLandmark(EventKind kind) {
    switch (kind) {
        case EventKind::TipUpdate:
        case EventKind::Plan:
        case EventKind::Replan:
        case EventKind::Fault:
        case EventKind::Start:
        case EventKind::Pause:
        case EventKind::Resume:
        case EventKind::Stop:
            return true;
        default:
            return false;
    }
}

ReviewEventList::ReviewEventList(const std::vector<SessionEvent>& events, QWidget* parent)
    : QWidget(parent),
      list_(new QListWidget),
      previous_(new QPushButton(tr("Previous"))),
      next_(new QPushButton(tr("Next"))) {
    for (const SessionEvent& e : events) {
        // Log lines can be many (one per second or more); the list is for landmarks, clicks
        // and edits. The full log is in the CSV export.
        if (e.kind == EventKind::Log) {
            continue;
        }
        events_.push_back(e);
        auto* item = new QListWidgetItem(describeEvent(e));
        if (e.kind == EventKind::Fault) {
            item->setForeground(QColor(220, 60, 50));
        } else if (isLandmark(e.kind)) {
            QFont bold = item->font();
            bold.setBold(true);
            item->setFont(bold);
        }
        list_->addItem(item);
    }
    previous_->setToolTip(tr("Jump to the previous operator update, replan, fault or run control"));
    next_->setToolTip(tr("Jump to the next operator update, replan, fault or run control"));
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(previous_);
    buttons->addWidget(next_);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(list_);
    layout->addLayout(buttons);
    connect(list_, &QListWidget::itemClicked, this, [this](QListWidgetItem* item) {
        const int row = list_->row(item);
        if (row >= 0) {
            emit seekRequested(events_[static_cast<std::size_t>(row)].t_s);
        }
    });
    connect(previous_, &QPushButton::clicked, this, [this] { jump(-1); });
    connect(next_, &QPushButton::clicked, this, [this] { jump(+1); });
}

void ReviewEventList::setTime(double t_s) {
    t_s_ = t_s;
    int row = -1;
    for (std::size_t i = 0; i < events_.size() && events_[i].t_s <= t_s; ++i) {
        row = static_cast<int>(i);
    }
    const QSignalBlocker block(list_);
    list_->setCurrentRow(row);
}

void ReviewEventList::jump(int direction) {
    // Strictly after (or before) the instant, with a little slack so that a jump from an
    // event's own instant moves on.
    constexpr double kSlack = 1e-9;
    if (direction > 0) {
        for (const SessionEvent& e : events_) {
            if (isLandmark(e.kind) && e.t_s > t_s_ + kSlack) {
                emit seekRequested(e.t_s);
                return;
            }
        }
    } else {
        for (auto it = events_.rbegin(); it != events_.rend(); ++it) {
            if (isLandmark(it->kind) && it->t_s < t_s_ - kSlack) {
                emit seekRequested(it->t_s);
                return;
            }
        }
    }
}

}  // namespace needlesteer::review
