#pragma once
// Finds, validates and loads Spectramap plugins, and hands out their factories by dotted id.
//
// An object passed to whoever needs plugins (no singleton), so tests build one over their own folders. It
// scans once, in the constructor, and is read-only afterwards: lookups are safe from any thread. Plugins are
// never unloaded, because the work objects they create run code that lives in the plugin's library.
#include <QObject>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "classify/spectralclassifier.h"
#include "plugin/camerasourceplugin.h"
#include "plugin/classifierplugin.h"
#include "plugin/pluginkind.h"
#include "plugin/pluginmetadata.h"

class QPluginLoader;

namespace spectramap {

enum class PluginStatus {
    Loaded,    // metadata valid, instance created, interface implemented
    Rejected,  // refused on its metadata (wrong interface or API version, bad metadata, duplicate id): no
               // code ran
    Failed,    // could not be read or loaded (not a plugin, missing symbols, instance() failed)
};
std::string pluginStatusName(PluginStatus status);  // "loaded", "rejected", "failed"

// One per library file found on the search path, in scan order.
struct PluginRecord {
    std::string file;  // absolute path
    // From the metadata; empty where it could not be read.
    std::string id;
    std::string name;
    std::string version;
    std::string kind;
    int apiVersion = 0;
    std::string description;
    Translations nameTranslations;  // by locale, from "name[xx]" (see pluginmetadata.h)
    Translations descriptionTranslations;
    std::optional<ThresholdInfo> threshold;       // classifiers
    std::vector<SourceOptionInfo> sourceOptions;  // sources: the settings they take
    PluginStatus status = PluginStatus::Failed;
    std::string reason;  // why it was rejected or failed; empty when loaded
};

// The plugin kinds this build knows: classifiers and camera sources.
std::vector<PluginKind> defaultPluginKinds();

class PluginRegistry {
  public:
    // SPECTRAMAP_PLUGIN_PATH (':'-separated, empty entries skipped), then lib/spectramap/plugins beside the
    // running program's bin/ folder (the build tree in a build, the prefix of an installed or relocated
    // package; the compiled-in build tree when there is none), then the configured install prefix's.
    static std::vector<std::filesystem::path> defaultSearchPath();
    // The last part of a plugin id ("sam" for "classifiers.sam"): the short name the CLI's --measure takes
    // and its reports print.
    static std::string shortName(const std::string& id);

    PluginRegistry();  // scans defaultSearchPath()
    // Scans the folders in order; missing folders are skipped and a folder listed twice is scanned once.
    // For a duplicate id the first file found wins.
    explicit PluginRegistry(std::vector<std::filesystem::path> searchPath,
                            std::vector<PluginKind> kinds = defaultPluginKinds());
    ~PluginRegistry();
    PluginRegistry(const PluginRegistry&) = delete;
    PluginRegistry& operator=(const PluginRegistry&) = delete;
    PluginRegistry(PluginRegistry&&) noexcept;
    PluginRegistry& operator=(PluginRegistry&&) noexcept;

    const std::vector<std::filesystem::path>& searchPath() const { return searchPath_; }
    const std::vector<PluginRecord>& records() const { return records_; }

    // Ids of the loaded plugins (of one kind, or all when kind is empty), sorted.
    std::vector<std::string> loadedIds(const std::string& kind = {}) const;
    bool isLoaded(const std::string& id) const;
    // The record of a loaded plugin; throws Error like createClassifier() when there is none.
    const PluginRecord& loadedRecord(const std::string& id) const;

    // The root object of a loaded plugin of Interface's kind. Throws Error when no such plugin is loaded.
    template <class Interface>
    const Interface* instance(const std::string& id) const {
        return qobject_cast<const Interface*>(rootObject(id, PluginInterfaceTraits<Interface>::kind));
    }

    // The id of the loaded classifier plugin named by its id or by its short name ("sam"), case-insensitive;
    // nullopt when none is loaded or the short name is ambiguous.
    std::optional<std::string> findClassifier(const std::string& idOrShortName) const;
    // A new classifier from the plugin with that id. Throws Error("no classifier plugin with id 'x' (loaded:
    // ...)") when there is none, and when the plugin returns no object.
    std::unique_ptr<SpectralClassifier> createClassifier(const std::string& id) const;
    // The threshold unit, range and default of a loaded classifier plugin (for the GUI's threshold control).
    const ThresholdInfo& classifierThreshold(const std::string& id) const;

    // A new, stopped frame source from the source plugin with that id ("sources.replay"). request.options are
    // checked against the plugin's declared options for request.target and completed with their defaults
    // first. Throws Error when there is no such plugin, an option is unknown, for another target or invalid,
    // the plugin cannot open the request (with
    // its reason) or opening fails.
    std::unique_ptr<FrameSource> openSource(const std::string& id, const SourceRequest& request) const;
    // The recording's camera record from the source plugin with that id (CameraSourcePlugin::cameraRecord),
    // the request checked and completed like openSource's. Throws Error like openSource.
    CameraRecord readCameraRecord(const std::string& id, const SourceRequest& request) const;

  private:
    struct Loaded {
        std::size_t record = 0;  // index into records_
        QObject* root = nullptr;
    };

    void scanFolder(const std::filesystem::path& folder);
    void scanFile(const std::filesystem::path& file);
    const Loaded* findLoaded(const std::string& id) const;
    const QObject* rootObject(const std::string& id, const std::string& kind) const;
    // The source plugin with that id, and the request with its options completed, once it says it can open
    // it.
    const CameraSourcePlugin* sourceFor(const std::string& id, const SourceRequest& request,
                                        SourceRequest& resolved) const;
    [[noreturn]] void throwNotLoaded(const std::string& id, const std::string& kind) const;

    std::vector<std::filesystem::path> searchPath_;
    std::vector<PluginKind> kinds_;
    std::vector<PluginRecord> records_;
    std::vector<Loaded> loaded_;
    std::vector<std::unique_ptr<QPluginLoader>> loaders_;  // kept so the libraries stay referenced
};

}  // namespace spectramap
