// spectramap-cli sources [--json] [--probe PATH]: the camera-source plugins found, what each can open, and
// (with --probe) which of them would open a given recording.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstdio>

#include "clicommand.h"
#include "cliparser.h"
#include "plugin/pluginregistry.h"

namespace spectramap::cli {

namespace {

QString q(const std::string& text) {
    return QString::fromStdString(text);
}

}  // namespace

int runSources(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "List the camera-source plugins (file replay, Cuvis, ...) and what each can open: recordings, "
        "cameras, simulated cameras. Plugins of this kind that were refused are listed with the reason.");
    parser.addOption({"json", "Print JSON instead of text."});
    parser.addOption(
        {"probe", "Also say which plugin can open this recording (and why the others cannot).", "path"});
    int exitCode = 0;
    if (!parseOrExplain(parser, arguments, exitCode)) return exitCode;
    if (!parser.positionalArguments().isEmpty()) {
        printError("sources takes no file arguments (use --probe PATH)");
        return kExitUsage;
    }
    const PluginRegistry registry;
    const std::string kind = PluginInterfaceTraits<CameraSourcePlugin>::kind;
    SourceRequest probeRequest;
    probeRequest.path = pathOption(parser, "probe");
    const bool probing = parser.isSet("probe");

    QJsonArray plugins;
    for (const PluginRecord& record : registry.records()) {
        if (record.kind != kind) continue;
        QJsonObject json;
        json["id"] = q(record.id);
        json["name"] = q(record.name);
        json["version"] = q(record.version);
        json["file"] = q(record.file);
        json["status"] = q(pluginStatusName(record.status));
        if (!record.reason.empty()) json["reason"] = q(record.reason);
        if (record.status == PluginStatus::Loaded) {
            const auto* plugin = registry.instance<CameraSourcePlugin>(record.id);
            QJsonArray targets;
            for (const SourceTargetInfo& t : plugin->targets()) {
                QJsonObject target;
                target["target"] = q(sourceTargetName(t.target));
                target["name"] = q(t.name);
                target["description"] = q(t.description);
                QJsonArray suffixes;
                for (const auto& s : t.fileSuffixes) suffixes.append(q(s));
                target["suffixes"] = suffixes;
                targets.append(target);
            }
            json["opens"] = targets;
            // The settings it takes (--source-option KEY=VALUE), as its metadata declares them.
            QJsonArray options;
            for (const SourceOptionInfo& o : record.sourceOptions) {
                QJsonObject option{{"key", q(o.key)},
                                   {"type", q(sourceOptionTypeName(o.type))},
                                   {"description", q(o.description)}};
                if (!o.unit.empty()) option["unit"] = q(o.unit);
                if (o.defaultValue) option["default"] = q(*o.defaultValue);
                if (o.min) option["min"] = *o.min;
                if (o.max) option["max"] = *o.max;
                QJsonArray values;
                for (const std::string& v : o.allowedValues) values.append(q(v));
                if (!values.isEmpty()) option["values"] = values;
                QJsonArray targetsOf;  // empty: every target
                for (SourceRequest::Target t : o.targets) targetsOf.append(q(sourceTargetName(t)));
                if (!targetsOf.isEmpty()) option["targets"] = targetsOf;
                options.append(option);
            }
            json["options"] = options;
            if (probing) {
                const SourceProbe probe = plugin->probe(probeRequest);
                QJsonObject p;
                p["can_open"] = probe.canOpen;
                if (probe.canOpen) p["as"] = q(probe.targetName);
                if (!probe.canOpen) p["reason"] = q(probe.reason);
                json["probe"] = p;
            }
        }
        plugins.append(json);
    }

    if (parser.isSet("json")) {
        std::printf("%s", QJsonDocument(plugins).toJson(QJsonDocument::Indented).constData());
        return kExitOk;
    }
    if (plugins.isEmpty()) {
        std::printf("No camera-source plugins found (see spectramap-cli plugins for the search path).\n");
        return kExitOk;
    }
    for (const auto& value : plugins) {
        const QJsonObject p = value.toObject();
        std::printf("%s  %s  %s  (%s)\n", p["id"].toString().toUtf8().constData(),
                    p["version"].toString().toUtf8().constData(), p["status"].toString().toUtf8().constData(),
                    p["name"].toString().toUtf8().constData());
        if (p.contains("reason")) std::printf("    why: %s\n", p["reason"].toString().toUtf8().constData());
        for (const auto& t : p["opens"].toArray()) {
            const QJsonObject target = t.toObject();
            std::printf("    opens %-12s %-16s %s\n", target["name"].toString().toUtf8().constData(),
                        ("[" + target["target"].toString() + "]").toUtf8().constData(),
                        target["description"].toString().toUtf8().constData());
        }
        for (const auto& o : p["options"].toArray()) {
            const QJsonObject option = o.toObject();
            QString type = option["type"].toString();
            if (option.contains("values")) {
                QStringList values;
                for (const auto& v : option["values"].toArray()) values << v.toString();
                type = values.join('|');
            }
            if (option.contains("unit")) type += " " + option["unit"].toString();
            const QString fallback =
                option.contains("default") ? ", default " + option["default"].toString() : "";
            QStringList targetsOf;
            for (const auto& t : option["targets"].toArray()) targetsOf << t.toString();
            const QString only = targetsOf.isEmpty() ? QString() : " [" + targetsOf.join(", ") + " only]";
            std::printf("    option %-18s %-28s %s%s\n", option["key"].toString().toUtf8().constData(),
                        (type + fallback).toUtf8().constData(),
                        option["description"].toString().toUtf8().constData(), only.toUtf8().constData());
        }
        if (p.contains("probe")) {
            const QJsonObject probe = p["probe"].toObject();
            if (probe["can_open"].toBool())
                std::printf("    probe: can open it as %s\n", probe["as"].toString().toUtf8().constData());
            else
                std::printf("    probe: cannot open it: %s\n",
                            probe["reason"].toString().toUtf8().constData());
        }
    }
    return kExitOk;
}

}  // namespace spectramap::cli
