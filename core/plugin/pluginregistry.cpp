#include "plugin/pluginregistry.h"

#include <QDir>
#include <QJsonObject>
#include <QLibrary>
#include <QPluginLoader>

#include <algorithm>
#include <cctype>
#include <exception>
#include <set>
#include <system_error>

#include "plugin/pluginpaths.h"  // generated (core/CMakeLists.txt)
#include "util/error.h"

namespace spectramap {

namespace fs = std::filesystem;

namespace {

std::string joined(const std::vector<std::string>& items, const std::string& separator = ", ") {
    std::string text;
    for (const auto& item : items) text += (text.empty() ? "" : separator) + item;
    return text;
}

// The canonical form when the path exists, so a folder or file reached twice (symlink, "a/../a") counts once.
fs::path canonicalOrAbsolute(const fs::path& path) {
    std::error_code ec;
    fs::path canonical = fs::canonical(path, ec);
    if (!ec) return canonical;
    return fs::absolute(path, ec).lexically_normal();
}

// Whatever the raw metadata says, even when it does not validate, so a rejected file is still recognisable.
void fillFromRawMetadata(PluginRecord& record, const QJsonObject& json) {
    record.id = json.value("id").toString().toStdString();
    record.name = json.value("name").toString().toStdString();
    record.version = json.value("version").toString().toStdString();
    record.kind = json.value("kind").toString().toStdString();
    record.apiVersion = json.value("apiVersion").toInt();
    record.description = json.value("description").toString().toStdString();
}

void fillFromMetadata(PluginRecord& record, const PluginMetadata& meta) {
    record.id = meta.id;
    record.name = meta.name;
    record.version = meta.version;
    record.kind = meta.kind;
    record.apiVersion = meta.apiVersion;
    record.description = meta.description;
    record.nameTranslations = meta.nameTranslations;
    record.descriptionTranslations = meta.descriptionTranslations;
    record.threshold = meta.threshold;
    record.sourceOptions = meta.sourceOptions;
}

}  // namespace

std::string pluginStatusName(PluginStatus status) {
    switch (status) {
        case PluginStatus::Loaded:
            return "loaded";
        case PluginStatus::Rejected:
            return "rejected";
        case PluginStatus::Failed:
            return "failed";
    }
    return "unknown";
}

std::vector<PluginKind> defaultPluginKinds() {
    return {PluginKind::of<ClassifierPlugin>(), PluginKind::of<CameraSourcePlugin>()};
}

std::vector<fs::path> PluginRegistry::defaultSearchPath() {
    std::vector<fs::path> path;
    const QStringList fromEnvironment =
        qEnvironmentVariable("SPECTRAMAP_PLUGIN_PATH").split(QDir::listSeparator(), Qt::SkipEmptyParts);
    for (const QString& folder : fromEnvironment) path.emplace_back(folder.toStdString());
    // Beside the running program: <dir>/bin/x finds <dir>/lib/spectramap/plugins, which is the build tree for
    // a build and the install prefix for an installed or relocated package. A program elsewhere (a test
    // runner) falls back to the build tree it was compiled in.
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    const fs::path besideExe = exe.parent_path().parent_path() / "lib" / "spectramap" / "plugins";
    if (!ec && fs::is_directory(besideExe, ec)) {
        path.push_back(besideExe);
    } else {
        path.emplace_back(buildconfig::kPluginBuildDir);
    }
    path.emplace_back(buildconfig::kPluginInstallDir);
    return path;
}

std::string PluginRegistry::shortName(const std::string& id) {
    const std::size_t dot = id.rfind('.');
    return dot == std::string::npos ? id : id.substr(dot + 1);
}

std::optional<std::string> PluginRegistry::findClassifier(const std::string& idOrShortName) const {
    std::string lower = idOrShortName;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    const std::vector<std::string> ids = loadedIds(PluginInterfaceTraits<ClassifierPlugin>::kind);
    for (const std::string& id : ids)
        if (id == lower) return id;
    // "sam" for "classifiers.sam": the last part of the id, as long as only one loaded classifier has it.
    std::optional<std::string> found;
    for (const std::string& id : ids)
        if (shortName(id) == lower) {
            if (found) return std::nullopt;
            found = id;
        }
    return found;
}

PluginRegistry::PluginRegistry() : PluginRegistry(defaultSearchPath()) {}

PluginRegistry::PluginRegistry(std::vector<fs::path> searchPath, std::vector<PluginKind> kinds)
    : searchPath_(std::move(searchPath)), kinds_(std::move(kinds)) {
    std::set<fs::path> seenFolders;
    for (const fs::path& folder : searchPath_) {
        const fs::path canonical = canonicalOrAbsolute(folder);
        if (seenFolders.insert(canonical).second) scanFolder(canonical);
    }
}

PluginRegistry::~PluginRegistry() = default;
PluginRegistry::PluginRegistry(PluginRegistry&&) noexcept = default;
PluginRegistry& PluginRegistry::operator=(PluginRegistry&&) noexcept = default;

void PluginRegistry::scanFolder(const fs::path& folder) {
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) return;  // a search-path entry that does not exist is not an error
    std::vector<fs::path> files;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        std::error_code typeError;
        if (!it->is_regular_file(typeError)) continue;
        if (QLibrary::isLibrary(QString::fromStdString(it->path().filename().string())))
            files.push_back(it->path());
    }
    std::sort(files.begin(), files.end());  // a stable order, so "the first wins" is reproducible
    for (const fs::path& file : files) {
        // The same library reached through a symlink (libx.so -> libx.so.1) is scanned once.
        const fs::path canonical = canonicalOrAbsolute(file);
        const bool seen = std::any_of(records_.begin(), records_.end(),
                                      [&](const PluginRecord& r) { return r.file == canonical.string(); });
        if (!seen) scanFile(file);
    }
}

void PluginRegistry::scanFile(const fs::path& file) {
    PluginRecord& record = records_.emplace_back();
    // QPluginLoader resolves relative names against Qt's library paths, not the working directory.
    record.file = canonicalOrAbsolute(file).string();
    auto reject = [&](PluginStatus status, std::string reason) {
        record.status = status;
        record.reason = std::move(reason);
    };

    auto loader = std::make_unique<QPluginLoader>(QString::fromStdString(record.file));
    // metaData() reads the library's metadata section without loading it: nothing below runs plugin code
    // until instance().
    const QJsonObject qtMetadata = loader->metaData();
    if (qtMetadata.isEmpty()) {
        const QString error = loader->errorString();
        return reject(PluginStatus::Failed,
                      "not a Qt plugin" + (error.isEmpty() ? std::string() : ": " + error.toStdString()));
    }
    const QJsonObject json = qtMetadata.value("MetaData").toObject();
    fillFromRawMetadata(record, json);

    const std::string iid = qtMetadata.value("IID").toString().toStdString();
    std::string interfaceName;
    int iidVersion = 0;
    splitPluginIid(iid, interfaceName, iidVersion);
    const auto kind = std::find_if(kinds_.begin(), kinds_.end(),
                                   [&](const PluginKind& k) { return k.interfaceName() == interfaceName; });
    if (kind == kinds_.end()) {
        std::vector<std::string> known;
        for (const auto& k : kinds_) known.push_back(k.iid);
        return reject(PluginStatus::Rejected, "implements the unknown interface '" + iid +
                                                  "' (this build knows: " + joined(known) + ")");
    }
    if (iidVersion != kind->apiVersion)
        return reject(PluginStatus::Rejected, "built for " + kind->name + " plugin API version " +
                                                  std::to_string(iidVersion) + " (" + iid +
                                                  "); this build supports API version " +
                                                  std::to_string(kind->apiVersion) + " (" + kind->iid + ")");

    PluginMetadata meta;
    try {
        meta = parsePluginMetadata(json);
    } catch (const Error& e) {
        return reject(PluginStatus::Rejected, e.what());
    }
    fillFromMetadata(record, meta);
    if (meta.kind != kind->name)
        return reject(PluginStatus::Rejected, "metadata says kind '" + meta.kind +
                                                  "' but the plugin implements " + kind->iid + " (kind '" +
                                                  kind->name + "')");
    if (meta.apiVersion != kind->apiVersion)
        return reject(PluginStatus::Rejected, "metadata apiVersion " + std::to_string(meta.apiVersion) +
                                                  " does not match its interface " + iid);
    if (const Loaded* first = findLoaded(meta.id))
        return reject(PluginStatus::Rejected,
                      "duplicate id '" + meta.id + "': already provided by " + records_[first->record].file);

    // The first plugin code that runs: a constructor that throws fails this plugin, not the program. The
    // plugin's instance function is called here directly, because an exception cannot be caught reliably
    // through QPluginLoader::instance() (QtCore is built without exception support); the loader then returns
    // the instance the plugin keeps. (A plugin that crashes outright, a segfault, takes the process with it:
    // plugins run in-process.)
    QLibrary library(QString::fromStdString(record.file));
    using InstanceFunction = QObject* (*)();
    if (const auto create = reinterpret_cast<InstanceFunction>(library.resolve("qt_plugin_instance"))) {
        try {
            create();
        } catch (const std::exception& e) {
            return reject(PluginStatus::Failed, std::string("its constructor threw: ") + e.what());
        } catch (...) {
            return reject(PluginStatus::Failed, "its constructor threw an unknown exception");
        }
    }
    QObject* root = loader->instance();
    if (!root) return reject(PluginStatus::Failed, "could not load: " + loader->errorString().toStdString());
    if (!kind->implementedBy(root))
        return reject(PluginStatus::Failed,
                      "its root object (" + std::string(root->metaObject()->className()) +
                          ") does not implement " + kind->iid + " (missing Q_INTERFACES?)");
    record.status = PluginStatus::Loaded;
    loaded_.push_back({records_.size() - 1, root});
    loaders_.push_back(std::move(loader));
}

const PluginRegistry::Loaded* PluginRegistry::findLoaded(const std::string& id) const {
    for (const Loaded& entry : loaded_)
        if (records_[entry.record].id == id) return &entry;
    return nullptr;
}

std::vector<std::string> PluginRegistry::loadedIds(const std::string& kind) const {
    std::vector<std::string> ids;
    for (const Loaded& entry : loaded_) {
        const PluginRecord& record = records_[entry.record];
        if (kind.empty() || record.kind == kind) ids.push_back(record.id);
    }
    std::sort(ids.begin(), ids.end());
    return ids;
}

bool PluginRegistry::isLoaded(const std::string& id) const {
    return findLoaded(id) != nullptr;
}

const PluginRecord& PluginRegistry::loadedRecord(const std::string& id) const {
    const Loaded* entry = findLoaded(id);
    if (!entry) throwNotLoaded(id, {});
    return records_[entry->record];
}

const QObject* PluginRegistry::rootObject(const std::string& id, const std::string& kind) const {
    const Loaded* entry = findLoaded(id);
    if (!entry) throwNotLoaded(id, kind);
    const PluginRecord& record = records_[entry->record];
    if (record.kind != kind)
        throw Error("plugin '" + id + "' is a " + record.kind + " plugin, not a " + kind + " plugin (" +
                    record.file + ")");
    return entry->root;
}

void PluginRegistry::throwNotLoaded(const std::string& id, const std::string& kind) const {
    std::string message = "no " + (kind.empty() ? std::string() : kind + " ") + "plugin with id '" + id + "'";
    const std::vector<std::string> ids = loadedIds(kind);
    if (ids.empty()) {
        std::vector<std::string> folders;
        for (const auto& folder : searchPath_) folders.push_back(folder.string());
        message += " (loaded: none; searched: " + (folders.empty() ? "nothing" : joined(folders)) + ")";
    } else {
        message += " (loaded: " + joined(ids) + ")";
    }
    // Say why a file that claims the id did not make it, which is usually the real question.
    for (const PluginRecord& record : records_)
        if (record.id == id && record.status != PluginStatus::Loaded)
            message += "; " + record.file + " was " + pluginStatusName(record.status) + ": " + record.reason;
    throw Error(message);
}

std::unique_ptr<SpectralClassifier> PluginRegistry::createClassifier(const std::string& id) const {
    const ClassifierPlugin* plugin = instance<ClassifierPlugin>(id);
    std::unique_ptr<SpectralClassifier> classifier;
    try {
        classifier = plugin->createClassifier();
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        throw Error("classifier plugin '" + id + "' failed to create its classifier: " + e.what() + " (" +
                    loadedRecord(id).file + ")");
    }
    if (!classifier)
        throw Error("classifier plugin '" + id + "' returned no classifier (" + loadedRecord(id).file + ")");
    return classifier;
}

const ThresholdInfo& PluginRegistry::classifierThreshold(const std::string& id) const {
    rootObject(id,
               PluginInterfaceTraits<ClassifierPlugin>::kind);  // throws when it is not a loaded classifier
    const PluginRecord& record = loadedRecord(id);
    return *record.threshold;  // validation guarantees a threshold for every classifier
}

const CameraSourcePlugin* PluginRegistry::sourceFor(const std::string& id, const SourceRequest& request,
                                                    SourceRequest& resolved) const {
    const CameraSourcePlugin* plugin = instance<CameraSourcePlugin>(id);
    resolved = request;
    try {
        resolved.options =
            resolveSourceOptions(loadedRecord(id).sourceOptions, request.options, request.target);
    } catch (const Error& e) {
        throw Error("source plugin '" + id + "': " + e.what());
    }
    const SourceProbe probe = plugin->probe(resolved);
    if (!probe.canOpen) throw Error("source plugin '" + id + "' cannot open this: " + probe.reason);
    return plugin;
}

CameraRecord PluginRegistry::readCameraRecord(const std::string& id, const SourceRequest& request) const {
    SourceRequest resolved;
    return sourceFor(id, request, resolved)->cameraRecord(resolved);
}

std::unique_ptr<FrameSource> PluginRegistry::openSource(const std::string& id,
                                                        const SourceRequest& request) const {
    SourceRequest resolved;
    std::unique_ptr<FrameSource> source = sourceFor(id, request, resolved)->open(resolved);
    if (!source) throw Error("source plugin '" + id + "' returned no source (" + loadedRecord(id).file + ")");
    return source;
}

}  // namespace spectramap
