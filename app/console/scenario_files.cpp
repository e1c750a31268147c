#include "app/console/scenario_files.h"

#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

#include "core/scenario/scenario_error.h"
#include "core/scenario/scenario_loader.h"
#include "core/scenario/scenario_writer.h"

namespace needlesteer::console {

ScenarioLoad loadScenario(const QString& path) {
    ScenarioLoad result;
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        result.error = QObject::tr("%1: cannot be read (%2)").arg(path, file.errorString());
        return result;
    }
    constexpr qint64 kMaxBytes = 16 * 1024 * 1024;  // a scenario is a few kB
    if (file.size() > kMaxBytes) {
        result.error = QObject::tr("%1: %2 bytes is too large for a scenario (at most 16 MB)")
                           .arg(path)
                           .arg(file.size());
        return result;
    }
    const QByteArray text = file.readAll();
    const std::string source = QFileInfo(path).fileName().toStdString();
    try {
        result.scenario = parseScenario(text.toStdString(), source);
        result.ok = true;
    } catch (const ScenarioError& e) {
        result.error = QString::fromStdString(e.what());
    } catch (const std::exception& e) {
        result.error = QObject::tr("%1: %2").arg(QString::fromStdString(source), e.what());
    }
    return result;
}

QString saveScenario(const Scenario& scenario, const QString& path) {
    std::string text;
    try {
        text = writeScenario(scenario);
    } catch (const std::exception& e) {
        return QObject::tr("The scenario cannot be written: %1").arg(e.what());
    }
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        return QObject::tr("%1: cannot be written (%2)").arg(path, file.errorString());
    }
    file.write(text.data(), static_cast<qint64>(text.size()));
    if (!file.commit()) {
        return QObject::tr("%1: cannot be written (%2)").arg(path, file.errorString());
    }
    return {};
}

}  // namespace needlesteer::console
