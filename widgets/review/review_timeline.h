#pragma once

#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QWidget>

#include "core/session/session_replay.h"
#include "widgets/review/replay_clock.h"

// The review's transport: play/pause, step one frame back or forward, speed, and a slider
// to seek, all acting on the one replay clock.
namespace needlesteer::review {

class ReviewTimeline : public QWidget {
    Q_OBJECT

  public:
    ReviewTimeline(ReplayClock& clock, const SessionReplay& replay, QWidget* parent = nullptr);

    void stepFrame(int direction);  // pauses, then the previous (-1) or next (+1) frame

    QPushButton* playButton() const { return play_; }
    QPushButton* stepBackButton() const { return back_; }
    QPushButton* stepForwardButton() const { return forward_; }
    QSlider* slider() const { return slider_; }
    QComboBox* speedBox() const { return speed_; }
    QString timeText() const { return time_->text(); }

  private:
    void showTime(double t_s);

    ReplayClock& clock_;
    const SessionReplay& replay_;
    QPushButton* play_;
    QPushButton* back_;
    QPushButton* forward_;
    QSlider* slider_;
    QComboBox* speed_;
    QLabel* time_;
};

}  // namespace needlesteer::review
