#include "core/procedure/run_state.h"

namespace needlesteer {

const char* toString(RunPhase phase) {
    switch (phase) {
        case RunPhase::Editing:
            return "Editing";
        case RunPhase::Planning:
            return "Planning";
        case RunPhase::Planned:
            return "Planned";
        case RunPhase::Inserting:
            return "Inserting";
        case RunPhase::Paused:
            return "Paused";
        case RunPhase::Stopped:
            return "Stopped";
        case RunPhase::Faulted:
            return "Faulted";
        case RunPhase::Done:
            return "Done";
    }
    return "?";
}

bool RunState::can(RunAction action) const {
    switch (action) {
        case RunAction::Plan:
            return phase_ == RunPhase::Editing || phase_ == RunPhase::Planned;
        case RunAction::Start:
            return phase_ == RunPhase::Planned;
        case RunAction::Pause:
            return phase_ == RunPhase::Inserting;
        case RunAction::Resume:
            return phase_ == RunPhase::Paused || phase_ == RunPhase::Stopped;
        case RunAction::Stop:
            return true;  // always available, whatever the state
        case RunAction::Reset:
            return phase_ != RunPhase::Inserting && phase_ != RunPhase::Planning &&
                   phase_ != RunPhase::Editing;
    }
    return false;
}

bool RunState::insertionUnderway() const {
    return phase_ == RunPhase::Inserting || phase_ == RunPhase::Paused ||
           phase_ == RunPhase::Stopped || phase_ == RunPhase::Faulted || phase_ == RunPhase::Done;
}

bool RunState::requestPlan() {
    if (!can(RunAction::Plan)) {
        return false;
    }
    phase_ = RunPhase::Planning;
    return true;
}

bool RunState::planFinished(bool valid) {
    if (phase_ != RunPhase::Planning) {
        return false;
    }
    phase_ = valid ? RunPhase::Planned : RunPhase::Editing;
    return true;
}

bool RunState::scenarioEdited() {
    if (phase_ != RunPhase::Planned) {
        return false;
    }
    phase_ = RunPhase::Editing;
    return true;
}

bool RunState::start() {
    if (!can(RunAction::Start)) {
        return false;
    }
    phase_ = RunPhase::Inserting;
    return true;
}

bool RunState::pause() {
    if (!can(RunAction::Pause)) {
        return false;
    }
    phase_ = RunPhase::Paused;
    return true;
}

bool RunState::resume() {
    if (!can(RunAction::Resume)) {
        return false;
    }
    phase_ = RunPhase::Inserting;
    return true;
}

bool RunState::stop() {
    if (phase_ != RunPhase::Inserting && phase_ != RunPhase::Paused) {
        return false;  // nothing moving: Stop is harmless and changes nothing
    }
    phase_ = RunPhase::Stopped;
    return true;
}

bool RunState::fault() {
    if (!insertionUnderway() || phase_ == RunPhase::Done) {
        return false;
    }
    phase_ = RunPhase::Faulted;
    return true;
}

bool RunState::finished() {
    if (phase_ != RunPhase::Inserting) {
        return false;
    }
    phase_ = RunPhase::Done;
    return true;
}

bool RunState::reset() {
    if (!can(RunAction::Reset)) {
        return false;
    }
    phase_ = RunPhase::Editing;
    return true;
}

}  // namespace needlesteer
