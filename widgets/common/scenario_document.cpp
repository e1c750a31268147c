#include "widgets/common/scenario_document.h"

#include <cmath>
#include <utility>

#include <QUndoCommand>

#include "core/geometry/polygon.h"

namespace needlesteer::widgets {

namespace {

// One undoable edit: the scenario before and after. Scenarios are a few hundred bytes of
// shapes, so whole copies keep undo exact (every field restored) at no real cost.
class ScenarioEditCommand : public QUndoCommand {
  public:
    ScenarioEditCommand(ScenarioDocument* document, Scenario before, Scenario after,
                        ScenarioPart part, const QString& text, int merge_key)
        : QUndoCommand(text),
          document_(document),
          before_(std::move(before)),
          after_(std::move(after)),
          part_(part),
          merge_key_(merge_key) {}

    void redo() override { document_->applyState(after_, part_); }
    void undo() override { document_->applyState(before_, part_); }

    // Qt merges only commands whose id() matches; -1 never merges.
    int id() const override { return merge_key_ < 0 ? -1 : 1000 + merge_key_; }
    bool mergeWith(const QUndoCommand* other) override {
        const auto* next = dynamic_cast<const ScenarioEditCommand*>(other);
        if (next == nullptr || next->part_ != part_ || next->text() != text()) {
            return false;
        }
        after_ = next->after_;
        return true;
    }

  private:
    ScenarioDocument* document_;
    Scenario before_;
    Scenario after_;
    ScenarioPart part_;
    int merge_key_;
};

}  // namespace

bool isFinite(const Eigen::Vector2d& p) {
    return std::isfinite(p.x()) && std::isfinite(p.y());
}

QString shapeProblem(const Polygon& polygon) {
    // core/geometry's definition of a simple polygon, the one the scenario loader applies.
    if (const auto problem = simplePolygonProblem(polygon)) {
        return QString::fromStdString(*problem);
    }
    return {};
}

QString shapeProblem(const Obstacle& obstacle) {
    if (const auto* c = std::get_if<Circle>(&obstacle.shape)) {
        if (!isFinite(c->center) || !std::isfinite(c->radius)) {
            return QObject::tr("the circle is not made of finite numbers");
        }
        if (c->radius <= 0.0) {
            return QObject::tr("a circle needs a radius above 0 mm");
        }
        return {};
    }
    return shapeProblem(std::get<Polygon>(obstacle.shape));
}

ScenarioDocument::ScenarioDocument(QObject* parent) : QObject(parent) {
    qRegisterMetaType<ScenarioPart>("needlesteer::widgets::ScenarioPart");
}

void ScenarioDocument::reset(const Scenario& scenario, const QString& file_path) {
    undo_stack_.clear();
    file_path_ = file_path;
    scenario_ = scenario;
    undo_stack_.setClean();
    emit changed(ScenarioPart::Whole);
}

void ScenarioDocument::markSaved(const QString& file_path) {
    file_path_ = file_path;
    undo_stack_.setClean();
}

void ScenarioDocument::applyState(const Scenario& scenario, ScenarioPart part) {
    scenario_ = scenario;
    emit changed(part);
}

bool ScenarioDocument::refuse(const QString& why) {
    last_error_ = why;
    return false;
}

bool ScenarioDocument::push(const Scenario& after, ScenarioPart part, const QString& text,
                            int merge_key) {
    last_error_.clear();
    undo_stack_.push(new ScenarioEditCommand(this, scenario_, after, part, text, merge_key));
    return true;
}

bool ScenarioDocument::setWorkspace(const Workspace& workspace) {
    if (const QString problem = shapeProblem(workspace.polygon); !problem.isEmpty()) {
        return refuse(tr("Workspace not changed: %1.").arg(problem));
    }
    if (workspace == scenario_.workspace) {
        return true;
    }
    Scenario after = scenario_;
    after.workspace = workspace;
    return push(after, ScenarioPart::Workspace,
                workspace.is_rect ? tr("Draw workspace rectangle") : tr("Draw workspace polygon"),
                -1);
}

std::string ScenarioDocument::freshObstacleId() const {
    for (int n = static_cast<int>(scenario_.obstacles.size()) + 1;; ++n) {
        const std::string id = "obstacle-" + std::to_string(n);
        if (obstacleIndex(id) < 0) {
            return id;
        }
    }
}

int ScenarioDocument::obstacleIndex(const std::string& id) const {
    for (std::size_t i = 0; i < scenario_.obstacles.size(); ++i) {
        if (scenario_.obstacles[i].id == id) {
            return static_cast<int>(i);
        }
    }
    return -1;
}

bool ScenarioDocument::addObstacle(Obstacle obstacle) {
    if (const QString problem = shapeProblem(obstacle); !problem.isEmpty()) {
        return refuse(tr("Obstacle not added: %1.").arg(problem));
    }
    if (obstacle.id.empty()) {
        obstacle.id = freshObstacleId();
    } else if (obstacleIndex(obstacle.id) >= 0) {
        return refuse(tr("Obstacle not added: the id '%1' is already used.")
                          .arg(QString::fromStdString(obstacle.id)));
    }
    Scenario after = scenario_;
    const QString text = tr("Add obstacle '%1'").arg(QString::fromStdString(obstacle.id));
    after.obstacles.push_back(std::move(obstacle));
    return push(after, ScenarioPart::Obstacles, text, -1);
}

bool ScenarioDocument::replaceObstacle(int index, const Obstacle& obstacle, const QString& what,
                                       int merge_key) {
    if (index < 0 || index >= static_cast<int>(scenario_.obstacles.size())) {
        return refuse(tr("No obstacle number %1 to change.").arg(index + 1));
    }
    if (const QString problem = shapeProblem(obstacle); !problem.isEmpty()) {
        return refuse(tr("Obstacle not changed: %1.").arg(problem));
    }
    const int other = obstacleIndex(obstacle.id);
    if (obstacle.id.empty() || (other >= 0 && other != index)) {
        return refuse(tr("Obstacle not changed: its id must be unique and not empty."));
    }
    if (obstacle == scenario_.obstacles[static_cast<std::size_t>(index)]) {
        return true;
    }
    Scenario after = scenario_;
    after.obstacles[static_cast<std::size_t>(index)] = obstacle;
    return push(after, ScenarioPart::Obstacles,
                tr("%1 obstacle '%2'").arg(what, QString::fromStdString(obstacle.id)), merge_key);
}

bool ScenarioDocument::removeObstacle(int index) {
    if (index < 0 || index >= static_cast<int>(scenario_.obstacles.size())) {
        return refuse(tr("No obstacle number %1 to delete.").arg(index + 1));
    }
    Scenario after = scenario_;
    const auto it = after.obstacles.begin() + index;
    const QString text = tr("Delete obstacle '%1'").arg(QString::fromStdString(it->id));
    after.obstacles.erase(it);
    return push(after, ScenarioPart::Obstacles, text, -1);
}

bool ScenarioDocument::setEntry(const Configuration& entry, const QString& what, int merge_key) {
    if (!isFinite(entry.position) || !std::isfinite(entry.angle_rad)) {
        return refuse(tr("Entry not changed: its position and angle must be finite numbers."));
    }
    if (entry == scenario_.entry) {
        return true;
    }
    Scenario after = scenario_;
    after.entry = entry;
    return push(after, ScenarioPart::Entry, what, merge_key);
}

bool ScenarioDocument::setTarget(const Target& target, const QString& what, int merge_key) {
    if (!isFinite(target.position) || !std::isfinite(target.radius_mm) || target.radius_mm <= 0.0) {
        return refuse(
            tr("Target not changed: it needs a finite position and a radius above "
               "0 mm."));
    }
    if (target == scenario_.target) {
        return true;
    }
    Scenario after = scenario_;
    after.target = target;
    return push(after, ScenarioPart::Target, what, merge_key);
}

bool ScenarioDocument::setSafetyMargin(double margin_mm) {
    if (!std::isfinite(margin_mm) || margin_mm < 0.0) {
        return refuse(tr("Safety margin not changed: it must be 0 mm or more."));
    }
    if (margin_mm == scenario_.safety_margin_mm) {
        return true;
    }
    Scenario after = scenario_;
    after.safety_margin_mm = margin_mm;
    return push(after, ScenarioPart::Margin, tr("Set safety margin to %1 mm").arg(margin_mm), -1);
}

bool ScenarioDocument::setNeedleCurvature(double kappa_max_per_mm) {
    if (!std::isfinite(kappa_max_per_mm) || kappa_max_per_mm <= 0.0) {
        return refuse(
            tr("Needle curvature not changed: kappa_max must be a positive number of 1/mm."));
    }
    if (kappa_max_per_mm == scenario_.needle.kappa_max_per_mm) {
        return true;
    }
    Scenario after = scenario_;
    after.needle.kappa_max_per_mm = kappa_max_per_mm;
    return push(
        after, ScenarioPart::Needle,
        tr("Set the needle's natural curvature to %1 1/mm").arg(kappa_max_per_mm, 0, 'g', 4), -1);
}

}  // namespace needlesteer::widgets
