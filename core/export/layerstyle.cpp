#include "export/layerstyle.h"

#include <QString>
#include <QXmlStreamWriter>

#include <initializer_list>
#include <map>
#include <utility>
#include <vector>

namespace spectramap {

namespace {

QString rgba(const Rgb8& c, int alpha = 255) {
    return QStringLiteral("%1,%2,%3,%4").arg(c.r).arg(c.g).arg(c.b).arg(alpha);
}

// A darker edge keeps neighbouring polygons of similar colours apart.
Rgb8 darker(const Rgb8& c) {
    return {static_cast<std::uint8_t>(c.r * 2 / 3), static_cast<std::uint8_t>(c.g * 2 / 3),
            static_cast<std::uint8_t>(c.b * 2 / 3)};
}

using Attributes = std::initializer_list<std::pair<const char*, QString>>;

void startElement(QXmlStreamWriter& xml, const char* name, Attributes attributes, bool empty = false) {
    if (empty)
        xml.writeEmptyElement(QLatin1String(name));
    else
        xml.writeStartElement(QLatin1String(name));
    for (const auto& [key, value] : attributes) xml.writeAttribute(QLatin1String(key), value);
}

// A renderer with no symbol levels, order-by or raster fallback, as QGIS writes its defaults.
void beginRenderer(QXmlStreamWriter& xml, const QString& type, const QString& attribute = {}) {
    startElement(xml, "renderer-v2",
                 {{"type", type}, {"symbollevels", "0"}, {"enableorderby", "0"}, {"forceraster", "0"}});
    if (!attribute.isEmpty()) xml.writeAttribute(QStringLiteral("attr"), attribute);
}

void beginDocument(QXmlStreamWriter& xml) {
    xml.setAutoFormatting(true);
    xml.writeStartDocument();
    xml.writeDTD(QStringLiteral("<!DOCTYPE qgis PUBLIC 'http://mrcc.com/qgis.dtd' 'SYSTEM'>"));
    startElement(xml, "qgis", {{"version", "3.28.0"}, {"styleCategories", "Symbology"}});
}

// One SimpleFill symbol. Its properties are written both as the Option map of QGIS >= 3.26 and as the
// <prop> list older QGIS 3 releases read.
void writeFillSymbol(QXmlStreamWriter& xml, const QString& name, const QString& fill,
                     const QString& fillStyle, const QString& outline) {
    const std::vector<std::pair<QString, QString>> props{
        {QStringLiteral("color"), fill},
        {QStringLiteral("joinstyle"), QStringLiteral("bevel")},
        {QStringLiteral("outline_color"), outline},
        {QStringLiteral("outline_style"), QStringLiteral("solid")},
        {QStringLiteral("outline_width"), QStringLiteral("0.26")},
        {QStringLiteral("outline_width_unit"), QStringLiteral("MM")},
        {QStringLiteral("style"), fillStyle}};
    startElement(
        xml, "symbol",
        {{"type", "fill"}, {"name", name}, {"alpha", "1"}, {"clip_to_extent", "1"}, {"force_rhr", "0"}});
    startElement(xml, "layer", {{"class", "SimpleFill"}, {"enabled", "1"}, {"locked", "0"}, {"pass", "0"}});
    startElement(xml, "Option", {{"type", "Map"}});
    for (const auto& [key, value] : props)
        startElement(xml, "Option", {{"type", "QString"}, {"name", key}, {"value", value}}, true);
    xml.writeEndElement();  // Option
    for (const auto& [key, value] : props) startElement(xml, "prop", {{"k", key}, {"v", value}}, true);
    xml.writeEndElement();  // layer
    xml.writeEndElement();  // symbol
}

std::string finish(QXmlStreamWriter& xml, QString& text) {
    xml.writeEndElement();  // qgis
    xml.writeEndDocument();
    return text.toStdString();
}

}  // namespace

std::vector<StyleCategory> mapStyleCategories(const SemanticMap& map) {
    std::map<int, StyleCategory> byId;
    for (const MapClass& cls : map.classes()) byId[cls.classId] = {cls.classId, cls.name, cls.colour};
    for (const auto& [id, feature] : map.features())
        byId.try_emplace(feature.classId, StyleCategory{feature.classId, feature.className, feature.colour});
    std::vector<StyleCategory> categories;
    for (auto& [id, category] : byId) categories.push_back(std::move(category));
    return categories;
}

std::string categorizedStyleQml(const std::vector<StyleCategory>& categories, const std::string& attribute) {
    QString text;
    QXmlStreamWriter xml(&text);
    beginDocument(xml);
    beginRenderer(xml, QStringLiteral("categorizedSymbol"), QString::fromStdString(attribute));
    xml.writeStartElement(QStringLiteral("categories"));
    for (std::size_t i = 0; i < categories.size(); ++i) {
        startElement(xml, "category",
                     {{"value", QString::number(categories[i].classId)},
                      {"symbol", QString::number(i)},
                      {"label", QString::fromStdString(categories[i].label)},
                      {"render", "true"}},
                     true);
    }
    xml.writeEndElement();  // categories
    xml.writeStartElement(QStringLiteral("symbols"));
    for (std::size_t i = 0; i < categories.size(); ++i)
        writeFillSymbol(xml, QString::number(i), rgba(categories[i].colour), QStringLiteral("solid"),
                        rgba(darker(categories[i].colour)));
    xml.writeEndElement();  // symbols
    xml.writeEndElement();  // renderer-v2
    return finish(xml, text);
}

std::string outlineStyleQml(const Rgb8& colour) {
    QString text;
    QXmlStreamWriter xml(&text);
    beginDocument(xml);
    beginRenderer(xml, QStringLiteral("singleSymbol"));
    xml.writeStartElement(QStringLiteral("symbols"));
    writeFillSymbol(xml, QStringLiteral("0"), rgba(colour, 0), QStringLiteral("no"), rgba(colour));
    xml.writeEndElement();  // symbols
    xml.writeEndElement();  // renderer-v2
    return finish(xml, text);
}

}  // namespace spectramap
