#pragma once

#include <QObject>
#include <QString>

#include "app/console/notice_banner.h"

class QMenu;
class QWidget;

namespace needlesteer::widgets {
class ScenarioDocument;
}

namespace needlesteer::console {

class LogPanel;
class ProcedureController;

// The console's files: scenarios opened and saved (with the recent-files menu and the last
// directory in QSettings) and recorded sessions opened for review. Every refusal says what
// was wrong and changes nothing; message boxes are window-modal but never block the event
// loop (Stop keeps working while the operator reads them).
class ConsoleFiles : public QObject {
    Q_OBJECT

  public:
    // `window` parents the dialogs; the procedure says whether an insertion is underway (no
    // scenario is opened then) and where sessions are recorded.
    ConsoleFiles(QWidget* window, widgets::ScenarioDocument& document, LogPanel& log,
                 const ProcedureController& procedure);

    void loadDefaultScenario();
    // Returns whether the file was opened (or saved); on error the document is unchanged.
    bool openScenarioFile(const QString& path);
    bool saveScenarioFile(const QString& path);
    // A recorded session in a review window; false (with a notice) when it is not one.
    bool openSessionFile(const QString& path);

    void openDialog();
    void openSessionDialog();
    void openExample();
    void saveDialog(bool ask_path);
    // True when the document has no unsaved changes or the operator discards them.
    bool maybeDiscardChanges();
    // The File > Open recent menu, filled now and after every open and save.
    void setRecentMenu(QMenu* menu);
    // "name * — needlesteer VERSION operator console".
    QString windowTitle() const;

  signals:
    void documentFileChanged();
    void statusMessage(const QString& text, int timeout_ms);
    void notice(NoticeBanner::Severity severity, const QString& key, const QString& what,
                const QString& todo);

  private:
    void addRecentFile(const QString& path);
    void rebuildRecentMenu();

    QWidget* window_;
    widgets::ScenarioDocument& document_;
    LogPanel& log_;
    const ProcedureController& procedure_;
    QMenu* recent_menu_ = nullptr;
};

}  // namespace needlesteer::console
