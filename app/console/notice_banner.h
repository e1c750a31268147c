#pragma once

#include <QElapsedTimer>
#include <QFrame>
#include <QHash>

class QLabel;
class QPushButton;

namespace needlesteer::console {

// A strip above the view that says what happened and what to do, in two sentences, until
// the operator dismisses it. Faults arrive from data streams, possibly every cycle: the
// same notice is shown once and repeats only bump a counter (never a dialog per message).
class NoticeBanner : public QFrame {
    Q_OBJECT

  public:
    enum class Severity { Info, Warning, Fault };

    explicit NoticeBanner(QWidget* parent = nullptr);

    // `key` identifies the kind of notice (e.g. "planner-failed"): a repeat with the same key
    // while shown updates the text and counts, it does not flash.
    void show(Severity severity, const QString& key, const QString& what_happened,
              const QString& what_to_do);
    void dismiss();
    bool isShown() const { return !current_key_.isEmpty(); }
    QString currentKey() const { return current_key_; }
    QString text() const;
    int repeats() const { return repeats_; }

  signals:
    void dismissed(const QString& key);

  private:
    QLabel* icon_ = nullptr;
    QLabel* label_ = nullptr;
    QPushButton* close_ = nullptr;
    QString current_key_;
    int repeats_ = 0;
};

}  // namespace needlesteer::console
