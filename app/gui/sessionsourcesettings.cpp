#include "sessionsourcesettings.h"

#include <QSettings>

#include <algorithm>

#include "pipeline/pluginsessionframes.h"
#include "plugin/pluginregistry.h"

namespace spectramap::gui {

namespace {

QString group() {
    return QStringLiteral("sessionSourceOptions/") + QString::fromLatin1(kSessionSourcePluginId);
}

}  // namespace

std::vector<SourceOptionInfo> sessionSourceOptions(const PluginRegistry& registry) {
    if (!registry.isLoaded(kSessionSourcePluginId)) return {};
    return sourceOptionsFor(registry.loadedRecord(kSessionSourcePluginId).sourceOptions,
                            SourceRequest::Target::Recording);
}

SourceOptions rememberedSessionSourceOptions(const PluginRegistry& registry) {
    const std::vector<SourceOptionInfo> declared = sessionSourceOptions(registry);
    QSettings settings;
    settings.beginGroup(group());
    SourceOptions options;
    for (const QString& key : settings.childKeys()) {
        const std::string name = key.toStdString();
        if (std::any_of(declared.begin(), declared.end(),
                        [&](const SourceOptionInfo& option) { return option.key == name; }))
            options[name] = settings.value(key).toString().toStdString();
    }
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
