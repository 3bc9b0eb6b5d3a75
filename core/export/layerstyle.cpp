#include "export/layerstyle.h"

#include <QString>
#include <QXmlStreamWriter>

#include <map>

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

void beginDocument(QXmlStreamWriter& xml) {
    xml.setAutoFormatting(true);
    xml.writeStartDocument();
    xml.writeDTD(QStringLiteral("<!DOCTYPE qgis PUBLIC 'http://mrcc.com/qgis.dtd' 'SYSTEM'>"));
    xml.writeStartElement(QStringLiteral("qgis"));
    xml.writeAttribute(QStringLiteral("version"), QStringLiteral("3.28.0"));
    xml.writeAttribute(QStringLiteral("styleCategories"), QStringLiteral("Symbology"));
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
    xml.writeStartElement(QStringLiteral("symbol"));
    xml.writeAttribute(QStringLiteral("type"), QStringLiteral("fill"));
    xml.writeAttribute(QStringLiteral("name"), name);
    xml.writeAttribute(QStringLiteral("alpha"), QStringLiteral("1"));
    xml.writeAttribute(QStringLiteral("clip_to_extent"), QStringLiteral("1"));
    xml.writeAttribute(QStringLiteral("force_rhr"), QStringLiteral("0"));
    xml.writeStartElement(QStringLiteral("layer"));
    xml.writeAttribute(QStringLiteral("class"), QStringLiteral("SimpleFill"));
    xml.writeAttribute(QStringLiteral("enabled"), QStringLiteral("1"));
    xml.writeAttribute(QStringLiteral("locked"), QStringLiteral("0"));
    xml.writeAttribute(QStringLiteral("pass"), QStringLiteral("0"));
    xml.writeStartElement(QStringLiteral("Option"));
    xml.writeAttribute(QStringLiteral("type"), QStringLiteral("Map"));
    for (const auto& [key, value] : props) {
        xml.writeEmptyElement(QStringLiteral("Option"));
        xml.writeAttribute(QStringLiteral("type"), QStringLiteral("QString"));
        xml.writeAttribute(QStringLiteral("name"), key);
        xml.writeAttribute(QStringLiteral("value"), value);
    }
    xml.writeEndElement();  // Option
    for (const auto& [key, value] : props) {
        xml.writeEmptyElement(QStringLiteral("prop"));
        xml.writeAttribute(QStringLiteral("k"), key);
        xml.writeAttribute(QStringLiteral("v"), value);
    }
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
    xml.writeStartElement(QStringLiteral("renderer-v2"));
    xml.writeAttribute(QStringLiteral("type"), QStringLiteral("categorizedSymbol"));
    xml.writeAttribute(QStringLiteral("attr"), QString::fromStdString(attribute));
    xml.writeAttribute(QStringLiteral("symbollevels"), QStringLiteral("0"));
    xml.writeAttribute(QStringLiteral("enableorderby"), QStringLiteral("0"));
    xml.writeAttribute(QStringLiteral("forceraster"), QStringLiteral("0"));
    xml.writeStartElement(QStringLiteral("categories"));
    for (std::size_t i = 0; i < categories.size(); ++i) {
        xml.writeEmptyElement(QStringLiteral("category"));
        xml.writeAttribute(QStringLiteral("value"), QString::number(categories[i].classId));
        xml.writeAttribute(QStringLiteral("symbol"), QString::number(i));
        xml.writeAttribute(QStringLiteral("label"), QString::fromStdString(categories[i].label));
        xml.writeAttribute(QStringLiteral("render"), QStringLiteral("true"));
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
    xml.writeStartElement(QStringLiteral("renderer-v2"));
    xml.writeAttribute(QStringLiteral("type"), QStringLiteral("singleSymbol"));
    xml.writeAttribute(QStringLiteral("symbollevels"), QStringLiteral("0"));
    xml.writeAttribute(QStringLiteral("enableorderby"), QStringLiteral("0"));
    xml.writeAttribute(QStringLiteral("forceraster"), QStringLiteral("0"));
    xml.writeStartElement(QStringLiteral("symbols"));
    writeFillSymbol(xml, QStringLiteral("0"), rgba(colour, 0), QStringLiteral("no"), rgba(colour));
    xml.writeEndElement();  // symbols
    xml.writeEndElement();  // renderer-v2
    return finish(xml, text);
}

}  // namespace spectramap
