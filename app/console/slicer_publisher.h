#pragma once

#include <memory>
#include <string>

#include <QElapsedTimer>
#include <QObject>
#include <QString>

#include "core/geometry/configuration.h"
#include "hw/link/slicer_server.h"

namespace needlesteer::widgets {
class ScenarioDocument;
}

namespace needlesteer::console {

class LogPanel;
class ProcedurePanel;
struct ProcessedFrame;

// The console's 3D Slicer server (docs/slicer.md): with slicer.listen set (or
// --slicer ADDR:PORT), the console serves the model's tip pose, the planned target and the
// rectified camera frame to Slicer's OpenIGTLinkIF module on a second port. The server's own
// thread does the sending; the GUI thread only hands it the newest of each.
class SlicerPublisher : public QObject {
    Q_OBJECT

  public:
    // An empty `listen` serves nothing; a bad or busy address is logged and serves nothing.
    SlicerPublisher(const std::string& listen, const widgets::ScenarioDocument& document,
                    ProcedurePanel& panel, LogPanel& log, QObject* parent);
    ~SlicerPublisher() override;

    void publishTip(const Configuration& tip);
    // At most 10 frames a second (the server would drop the rest anyway).
    void publishFrame(const ProcessedFrame& frame);
    void updatePanel();
    link::SlicerServer* server() const { return server_.get(); }

  private:
    void publishTarget();

    const widgets::ScenarioDocument& document_;
    ProcedurePanel& panel_;
    std::unique_ptr<link::SlicerServer> server_;
    QString address_;
    QElapsedTimer frame_clock_;
};

}  // namespace needlesteer::console
