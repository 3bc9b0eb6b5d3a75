#include "plugintexts.h"

#include <QLocale>

namespace spectramap::gui {

namespace {
// The locale the translator was chosen by (main.cpp loads the .qm for QLocale()).
QString inUserLanguage(const std::string& text, const Translations& translations) {
    return QString::fromStdString(translated(text, translations, QLocale().name().toStdString()));
}
}  // namespace

QString pluginName(const PluginRecord& record) {
    return inUserLanguage(record.name, record.nameTranslations);
}

QString pluginDescription(const PluginRecord& record) {
    return inUserLanguage(record.description, record.descriptionTranslations);
}

QString thresholdDescription(const ThresholdInfo& threshold) {
    return inUserLanguage(threshold.description, threshold.descriptionTranslations);
}

QString sourceOptionDescription(const SourceOptionInfo& option) {
    return inUserLanguage(option.description, option.descriptionTranslations);
}

}  // namespace spectramap::gui
