#include "sessionsourcesettings.h"

#include <QSettings>

#include "pipeline/pluginsessionframes.h"

namespace spectramap::gui {

namespace {

QString group() {
    return QStringLiteral("sessionSourceOptions/") + QString::fromLatin1(kSessionSourcePluginId);
}

}  // namespace

SourceOptions rememberedSessionSourceOptions() {
    QSettings settings;
    settings.beginGroup(group());
    SourceOptions options;
    for (const QString& key : settings.childKeys())
        options[key.toStdString()] = settings.value(key).toString().toStdString();
    return options;
}

void rememberSessionSourceOptions(const SourceOptions& options) {
    QSettings settings;
    settings.beginGroup(group());
    settings.remove(QString());  // the group's keys: an option left empty is no longer given
    for (const auto& entry : options)
        settings.setValue(QString::fromStdString(entry.first), QString::fromStdString(entry.second));
}

}  // namespace spectramap::gui
