#pragma once

#include <QLabel>
#include <QMainWindow>

#include <memory>

#include "core/session/session_replay.h"
#include "widgets/review/replay_clock.h"

// The review mode: one recorded session replayed, frame by frame, with the plots in sync.
// The timeline (play, pause, speed, step, seek), the frame of the instant with its overlay,
// the DC/omega and insertion-error plots with a cursor at the same instant, the event list
// that jumps to each update, replan and fault, and the session summary. Everything follows
// one ReplayClock, which the caller owns and may drive (a ReplayTicker in the application,
// the test itself in tests).
namespace needlesteer::review {

class ReviewChart;
class ReviewEventList;
class ReviewFrameView;
class ReviewTimeline;
class SessionSummaryView;

class ReviewWindow : public QMainWindow {
    Q_OBJECT

  public:
    // `clock` must outlive the window; its range is set to the session's.
    ReviewWindow(std::unique_ptr<SessionReplay> replay, ReplayClock& clock,
                 QWidget* parent = nullptr);
    ~ReviewWindow() override;

    ReviewFrameView* frameView() const { return frame_view_; }
    ReviewChart* dutyCycleChart() const { return dc_chart_; }
    ReviewChart* errorChart() const { return error_chart_; }
    ReviewEventList* eventList() const { return events_; }
    ReviewTimeline* timeline() const { return timeline_; }
    SessionSummaryView* summaryView() const { return summary_; }
    const SessionReplay& replay() const { return *replay_; }

  private:
    void showInstant(double t_s);

    std::unique_ptr<SessionReplay> replay_;
    ReplayClock& clock_;
    ReviewFrameView* frame_view_;
    ReviewChart* dc_chart_;
    ReviewChart* error_chart_;
    ReviewEventList* events_;
    ReviewTimeline* timeline_;
    SessionSummaryView* summary_;
    QLabel* status_;
    std::optional<std::size_t> shown_frame_;
};

}  // namespace needlesteer::review
