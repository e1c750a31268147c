#include "app/console/notice_banner.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>

namespace needlesteer::console {

NoticeBanner::NoticeBanner(QWidget* parent) : QFrame(parent) {
    setObjectName(QStringLiteral("noticeBanner"));
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(10, 6, 6, 6);
    icon_ = new QLabel(this);
    icon_->setFixedWidth(22);
    label_ = new QLabel(this);
    label_->setWordWrap(true);
    label_->setTextFormat(Qt::RichText);
    close_ = new QPushButton(tr("Dismiss"), this);
    close_->setFocusPolicy(Qt::NoFocus);  // keep Space and Esc for Stop
    layout->addWidget(icon_);
    layout->addWidget(label_, 1);
    layout->addWidget(close_);
    connect(close_, &QPushButton::clicked, this, &NoticeBanner::dismiss);
    setVisible(false);
}

void NoticeBanner::show(Severity severity, const QString& key, const QString& what_happened,
                        const QString& what_to_do) {
    repeats_ = key == current_key_ ? repeats_ + 1 : 0;
    current_key_ = key;
    const char* style = severity == Severity::Fault
                            ? "background:#5c1f1f; border:1px solid #c62828; color:#ffebee;"
                        : severity == Severity::Warning
                            ? "background:#4a3a14; border:1px solid #f9a825; color:#fff8e1;"
                            : "background:#1f3a4d; border:1px solid #29b6f6; color:#e1f5fe;";
    setStyleSheet(
        QStringLiteral(
            "#noticeBanner{%1 border-radius:4px;} QLabel{background:transparent; border:none;}")
            .arg(QString::fromLatin1(style)));
    icon_->setText(severity == Severity::Fault     ? QStringLiteral("⛔")
                   : severity == Severity::Warning ? QStringLiteral("⚠")
                                                   : QStringLiteral("ℹ"));
    QString html = QStringLiteral("<b>%1</b>").arg(what_happened.toHtmlEscaped());
    if (!what_to_do.isEmpty()) {
        html += QStringLiteral("&nbsp;&nbsp;%1").arg(what_to_do.toHtmlEscaped());
    }
    if (repeats_ > 0) {
        html += QStringLiteral(" <i>(%1 times)</i>").arg(repeats_ + 1);
    }
    label_->setText(html);
    setVisible(true);
}

void NoticeBanner::dismiss() {
    const QString key = current_key_;
    current_key_.clear();
    repeats_ = 0;
    setVisible(false);
    emit dismissed(key);
}

QString NoticeBanner::text() const {
    return label_->text();
}

}  // namespace needlesteer::console
