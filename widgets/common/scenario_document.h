#pragma once

#include <QObject>
#include <QString>
#include <QUndoStack>

#include "core/scenario/scenario.h"

namespace needlesteer::widgets {

// Which part of the scenario an edit touched, so views repaint and the console replans
// only what depends on it.
enum class ScenarioPart { Workspace, Obstacles, Entry, Target, Margin, Needle, Whole };

// The scenario being edited in the console: the operator's workspace, obstacles, entry and
// target of the paper's initialisation step (section VI-A). Every edit goes through an
// undoable command on the document's QUndoStack; replacing the whole scenario (open, new)
// clears the history, since undoing across files would surprise an operator.
class ScenarioDocument : public QObject {
    Q_OBJECT

  public:
    explicit ScenarioDocument(QObject* parent = nullptr);

    const Scenario& scenario() const { return scenario_; }
    QUndoStack* undoStack() { return &undo_stack_; }

    // Replaces the scenario (a file was opened or a new one started) and clears the undo
    // history. `file_path` is empty for a scenario that has no file yet (built-in example).
    void reset(const Scenario& scenario, const QString& file_path);
    QString filePath() const { return file_path_; }
    bool isModified() const { return !undo_stack_.isClean(); }
    // The scenario was written to `file_path`: that state is the new clean state.
    void markSaved(const QString& file_path);

    // Undoable edits. Each returns false, changes nothing and sets lastError() when the
    // edit would make a degenerate shape (a polygon with fewer than 3 vertices, a zero or
    // negative radius, a non-finite number) or names an obstacle that does not exist.
    // Edits that change nothing push nothing.
    bool setWorkspace(const Workspace& workspace);
    bool addObstacle(Obstacle obstacle);  // an empty id gets a fresh one ("obstacle-3")
    // Move or resize: `merge_key` >= 0 merges consecutive edits with the same key into one
    // undo step (keyboard nudges of one obstacle).
    bool replaceObstacle(int index, const Obstacle& obstacle, const QString& what,
                         int merge_key = -1);
    bool removeObstacle(int index);
    bool setEntry(const Configuration& entry, const QString& what, int merge_key = -1);
    bool setTarget(const Target& target, const QString& what, int merge_key = -1);
    bool setSafetyMargin(double margin_mm);
    // The identified natural curvature kappa_max (the calibration wizard's result).
    bool setNeedleCurvature(double kappa_max_per_mm);

    QString lastError() const { return last_error_; }
    int obstacleIndex(const std::string& id) const;  // -1 when absent
    std::string freshObstacleId() const;

    // Applies a state without recording it: the undo commands' only way in.
    void applyState(const Scenario& scenario, ScenarioPart part);

  signals:
    // After every change: edit, undo, redo or reset (then part == Whole).
    void changed(needlesteer::widgets::ScenarioPart part);

  private:
    bool push(const Scenario& after, ScenarioPart part, const QString& text, int merge_key);
    bool refuse(const QString& why);

    Scenario scenario_;
    QString file_path_;
    QString last_error_;
    QUndoStack undo_stack_;
};

// Shape checks shared by the document and the click tools (plane millimetres).
bool isFinite(const Eigen::Vector2d& p);
// Empty when usable; otherwise what is wrong, in words for the operator.
QString shapeProblem(const Polygon& polygon);
QString shapeProblem(const Obstacle& obstacle);

}  // namespace needlesteer::widgets

Q_DECLARE_METATYPE(needlesteer::widgets::ScenarioPart)
