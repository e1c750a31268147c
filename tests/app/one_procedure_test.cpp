#include <filesystem>
#include <memory>

#include <gtest/gtest.h>
#include <QTemporaryDir>

#include "app/console/procedure_controller.h"
#include "core/scenario/scenario_loader.h"
#include "sim/closed_loop_simulation.h"

// One insertion procedure: the console runs what `needlesteer simulate` measures. The same
// simulated run is hosted once by the simulator itself and once by the console's adapter
// (ProcedureController, on the simulator's clock, its frames and clicks arriving through the
// console's own slots), and ends in the same place to the micrometre's thousandth.
namespace needlesteer::console {
namespace {

// The console's adapter as the host of a simulated run: commands go to its slots, frames to
// onCameraFrame as the camera thread hands them over, the time is the simulator's.
class ConsoleHost : public sim::ProcedureHost {
  public:
    explicit ConsoleHost(sim::HostParts parts) : parts_(std::move(parts)) {
        document_.reset(parts_.scenario, QString());
        ProcedureController::RigFactory rigs = [factory = parts_.rig_factory](const Scenario&,
                                                                              std::string& error) {
            return factory(error);
        };
        controller_ = std::make_unique<ProcedureController>(
            &document_, *parts_.planner, std::move(rigs), [this] { return now_; }, nullptr,
            parts_.policy);
        controller_->setTimerEnabled(false);
        controller_->setSessionFolder(sessions_.path().toStdString());
    }

    void step(double t_s, std::vector<OperatorCommand> commands, std::optional<ScenarioEdit>,
              std::vector<FrameObservation> frames) override {
        // The edit of a run without scenario events is the opening one: the document holds it.
        now_ = t_s;
        bool stepped = false;
        for (const OperatorCommand& c : commands) {
            stepped = true;
            switch (c.kind) {
                case OperatorCommand::Kind::Plan:
                    controller_->plan();
                    break;
                case OperatorCommand::Kind::Start:
                    controller_->start();
                    break;
                case OperatorCommand::Kind::Pause:
                    controller_->pause();
                    break;
                case OperatorCommand::Kind::Resume:
                    controller_->resume();
                    break;
                case OperatorCommand::Kind::Stop:
                    controller_->stop();
                    break;
                case OperatorCommand::Kind::Reset:
                    controller_->reset();
                    break;
                case OperatorCommand::Kind::CorrectTip:
                    controller_->correctTip(c.tip);
                    break;
                case OperatorCommand::Kind::SetAutomaticTracking:
                    controller_->setAutomaticTracking(c.on);
                    break;
            }
        }
        for (const FrameObservation& f : frames) {
            stepped = true;
            ProcessedFrame frame;
            frame.index = ++frames_;
            frame.tracked = f.tracked;
            frame.tip_found = f.tip_found;
            frame.tip = f.tip;
            frame.depth_mm = f.depth_mm;
            frame.track_state = QString::fromStdString(f.track_state);
            frame.reason = QString::fromStdString(f.reason);
            controller_->onCameraFrame(frame);
        }
        if (!stepped) {
            controller_->tick();
        }
    }
    const InsertionSupervisor& supervisor() const override { return controller_->supervisor(); }

  private:
    sim::HostParts parts_;
    QTemporaryDir sessions_;
    widgets::ScenarioDocument document_;
    double now_ = 0.0;
    qint64 frames_ = 0;
    std::unique_ptr<ProcedureController> controller_;
};

Scenario paperSingleArc() {
    return loadScenarioFile(std::string(NEEDLESTEER_SOURCE_DIR) +
                            "/resources/scenarios/paper-single-arc.json");
}

void expectTheSameRun(sim::FeedbackMode feedback, std::uint64_t seed) {
    sim::SimulationOptions options;
    options.feedback = feedback;
    options.seed = seed;
    const Scenario scenario = paperSingleArc();
    const sim::SimulationResult direct = sim::simulateInsertion(scenario, options);
    const sim::SimulationResult console = sim::simulateInsertion(
        scenario, options,
        [](sim::HostParts parts) { return std::make_unique<ConsoleHost>(std::move(parts)); });
    ASSERT_EQ(direct.end_reason, "plan_complete");
    EXPECT_EQ(console.end_reason, direct.end_reason);
    EXPECT_NEAR(console.final_error_mm, direct.final_error_mm, 1e-6);
    EXPECT_EQ(console.updates, direct.updates);
    EXPECT_EQ(console.replans, direct.replans);
    EXPECT_DOUBLE_EQ(console.curvature_ratio, direct.curvature_ratio);
    EXPECT_GT(direct.updates, 0);
}

TEST(OneProcedure, TheConsolesAdapterEndsAnOperatorRunWhereSimulateDoes) {
    expectTheSameRun(sim::FeedbackMode::Operator, 3);
}

TEST(OneProcedure, TheConsolesAdapterEndsATrackingRunWhereSimulateDoes) {
    expectTheSameRun(sim::FeedbackMode::Tracking, 5);
}

}  // namespace
}  // namespace needlesteer::console
