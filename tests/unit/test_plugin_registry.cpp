// The plugin registry: discovery, metadata validation before any plugin code runs, rejection reasons, typed
// lookup. Needs no correct kernel: a created classifier only has to be the right measure's (the similarity
// kernel library's type, seen through the plugin interface).
#include <gtest/gtest.h>

#include <QByteArray>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <string>

#include "errors.h"
#include "plugin/pluginmetadata.h"
#include "plugin/pluginregistry.h"
#include "similarity/similarityclassifier.h"
#include "util/error.h"

namespace spectramap {
namespace {

namespace fs = std::filesystem;

const fs::path kBuildPluginDir = SPECTRAMAP_PLUGIN_BUILD_DIR;
const fs::path kTestPluginDir = SPECTRAMAP_TEST_PLUGIN_DIR;
const fs::path kTestThrowingPluginDir = SPECTRAMAP_TEST_THROWING_PLUGIN_DIR;

const PluginRecord* recordByFile(const PluginRegistry& registry, const std::string& fileNamePart) {
    for (const auto& record : registry.records())
        if (fs::path(record.file).filename().string().find(fileNamePart) != std::string::npos) return &record;
    return nullptr;
}

std::string errorOf(const std::function<void()>& action) {
    try {
        action();
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

// The measure of a built-in plugin's classifier; nullopt when it is not the similarity kernel library's.
std::optional<SimilarityMeasure> measureOf(const std::unique_ptr<SpectralClassifier>& classifier) {
    const auto* similarity = dynamic_cast<const SimilarityClassifier*>(classifier.get());
    if (!similarity) return std::nullopt;
    return similarity->measure();
}

bool testPluginCodeRan(const std::string& name) {
    return qgetenv("SPECTRAMAP_TEST_PLUGIN_CODE_RAN").toStdString().find(name) != std::string::npos;
}

// Restores an environment variable when the test ends.
class ScopedEnv {
  public:
    ScopedEnv(const char* name, const QByteArray& value)
        : name_(name), hadValue_(qEnvironmentVariableIsSet(name)), old_(qgetenv(name)) {
        qputenv(name, value);
    }
    ~ScopedEnv() { hadValue_ ? qputenv(name_, old_) : qunsetenv(name_); }

  private:
    const char* name_;
    bool hadValue_;
    QByteArray old_;
};

// --- Loading the built-in classifiers ---------------------------------------------------------------------

TEST(PluginRegistry, LoadsEveryBuiltInClassifierFromTheBuildTree) {
    const PluginRegistry registry({kBuildPluginDir});
    for (const auto measure : {SimilarityMeasure::Sam, SimilarityMeasure::Sid, SimilarityMeasure::Scm,
                               SimilarityMeasure::Euclidean}) {
        const std::string id = "classifiers." + measureName(measure);
        SCOPED_TRACE(id);
        ASSERT_TRUE(registry.isLoaded(id));
        const PluginRecord& record = registry.loadedRecord(id);
        EXPECT_EQ(record.status, PluginStatus::Loaded);
        EXPECT_EQ(record.kind, "classifier");
        EXPECT_EQ(record.apiVersion, 2);
        EXPECT_TRUE(record.reason.empty());
        EXPECT_TRUE(fs::path(record.file).is_absolute());
        EXPECT_FALSE(record.name.empty());
        EXPECT_FALSE(record.version.empty());
        ASSERT_TRUE(record.threshold.has_value());

        const auto byId = registry.createClassifier(id);
        ASSERT_NE(byId, nullptr);
        EXPECT_EQ(measureOf(byId), measure);
        EXPECT_FALSE(byId->implementation().empty()) << "the kernel names its instruction set";
        const auto again = registry.createClassifier(id);
        ASSERT_NE(again, nullptr);
        EXPECT_NE(byId.get(), again.get()) << "every call creates a new work object";
    }
    for (const auto& record : registry.records())
        EXPECT_EQ(record.status, PluginStatus::Loaded) << record.file << ": " << record.reason;
    EXPECT_EQ(registry.loadedIds("classifier"),
              (std::vector<std::string>{"classifiers.euclidean", "classifiers.sam", "classifiers.scm",
                                        "classifiers.sid"}));
}

TEST(PluginRegistry, ThresholdMetadataIsInNaturalUnits) {
    const PluginRegistry registry({kBuildPluginDir});
    const ThresholdInfo& sam = registry.classifierThreshold("classifiers.sam");
    EXPECT_EQ(sam.unit, "rad");
    EXPECT_EQ(sam.displayUnit, "deg");
    EXPECT_DOUBLE_EQ(sam.min, 0.0);
    EXPECT_NEAR(sam.max, std::numbers::pi / 2, 1e-12);
    EXPECT_NEAR(sam.defaultValue, 20 * std::numbers::pi / 255, 1e-3);  // the paper's "variance 20"
    EXPECT_NEAR(sam.toDisplay(sam.defaultValue), 14.1, 0.05);
    EXPECT_NEAR(sam.fromDisplay(sam.toDisplay(0.3)), 0.3, 1e-12);

    const ThresholdInfo& sid = registry.classifierThreshold("classifiers.sid");
    EXPECT_EQ(sid.unit, "nats");
    EXPECT_DOUBLE_EQ(sid.defaultValue, 0.1);
    EXPECT_DOUBLE_EQ(sid.max, 10.0);
    EXPECT_DOUBLE_EQ(sid.toDisplay(0.5), 0.5);

    const ThresholdInfo& scm = registry.classifierThreshold("classifiers.scm");
    EXPECT_EQ(scm.unit, "rad");
    EXPECT_NEAR(scm.max, std::numbers::pi, 1e-12);
    EXPECT_DOUBLE_EQ(scm.defaultValue, 0.35);

    const ThresholdInfo& euclidean = registry.classifierThreshold("classifiers.euclidean");
    EXPECT_EQ(euclidean.unit, "data units");
    EXPECT_NE(euclidean.description.find("threshold sweep"), std::string::npos);
}

TEST(PluginRegistry, RelativeFolderStillLoads) {
    // QPluginLoader resolves relative names against Qt's library paths; the registry must pass absolute ones.
    const fs::path relative = fs::relative(kBuildPluginDir, fs::current_path());
    ASSERT_FALSE(relative.is_absolute());
    const PluginRegistry registry({relative});
    EXPECT_TRUE(registry.isLoaded("classifiers.sam"));
    for (const auto& record : registry.records())
        EXPECT_TRUE(fs::path(record.file).is_absolute()) << record.file;
}

TEST(PluginRegistry, FolderListedTwiceIsScannedOnce) {
    const PluginRegistry registry({kBuildPluginDir, kBuildPluginDir / ".", kBuildPluginDir});
    EXPECT_EQ(registry.records().size(), registry.loadedIds().size());
    for (const auto& record : registry.records())
        EXPECT_EQ(record.status, PluginStatus::Loaded) << record.reason;
}

// --- Rejections and failures
// --------------------------------------------------------------------------------

TEST(PluginRegistry, WrongApiVersionIsRejectedBeforeItsCodeRuns) {
    const PluginRegistry registry({kBuildPluginDir, kTestPluginDir});
    const PluginRecord* record = recordByFile(registry, "wrongapi");
    ASSERT_NE(record, nullptr);
    EXPECT_EQ(record->status, PluginStatus::Rejected);
    EXPECT_EQ(record->id, "classifiers.wrongapi") << "the record still says which plugin it was";
    EXPECT_NE(record->reason.find("API version 3"), std::string::npos) << record->reason;
    EXPECT_NE(record->reason.find("supports API version 2"), std::string::npos) << record->reason;
    EXPECT_FALSE(testPluginCodeRan("wrongapi"));
    EXPECT_FALSE(registry.isLoaded("classifiers.wrongapi"));

    const std::string message = errorOf([&] { registry.createClassifier("classifiers.wrongapi"); });
    EXPECT_NE(message.find("no classifier plugin with id 'classifiers.wrongapi'"), std::string::npos)
        << message;
    EXPECT_NE(message.find("was rejected: built for classifier plugin API version 3"), std::string::npos)
        << message;
}

// A plugin built before SpectralClassifier::measure() left the interface (/1) is refused, not called.
TEST(PluginRegistry, PluginOfTheOldApiIsRejectedBeforeItsCodeRuns) {
    const PluginRegistry registry({kTestPluginDir});
    const PluginRecord* record = recordByFile(registry, "oldapi");
    ASSERT_NE(record, nullptr);
    EXPECT_EQ(record->status, PluginStatus::Rejected);
    EXPECT_NE(
        record->reason.find("built for classifier plugin API version 1 (org.spectramap.ClassifierPlugin/1)"),
        std::string::npos)
        << record->reason;
    EXPECT_FALSE(testPluginCodeRan("oldapi"));
}

TEST(PluginRegistry, InvalidMetadataIsRejectedBeforeItsCodeRuns) {
    const PluginRegistry registry({kTestPluginDir});
    const PluginRecord* record = recordByFile(registry, "badmeta");
    ASSERT_NE(record, nullptr);
    EXPECT_EQ(record->status, PluginStatus::Rejected);
    EXPECT_NE(record->reason.find("invalid plugin metadata"), std::string::npos) << record->reason;
    EXPECT_NE(record->reason.find("missing 'apiVersion'"), std::string::npos) << record->reason;
    EXPECT_NE(record->reason.find("not a dotted lower-case id"), std::string::npos) << record->reason;
    EXPECT_FALSE(testPluginCodeRan("badmeta"));
}

TEST(PluginRegistry, DuplicateIdIsRejectedNamingTheFirstFile) {
    const PluginRegistry registry({kBuildPluginDir, kTestPluginDir});
    const PluginRecord* real = recordByFile(registry, "spectramap_classifier_sam");
    const PluginRecord* duplicate = recordByFile(registry, "duplicate");
    ASSERT_NE(real, nullptr);
    ASSERT_NE(duplicate, nullptr);
    EXPECT_EQ(real->status, PluginStatus::Loaded);
    EXPECT_EQ(duplicate->status, PluginStatus::Rejected);
    EXPECT_NE(duplicate->reason.find("duplicate id 'classifiers.sam'"), std::string::npos)
        << duplicate->reason;
    EXPECT_NE(duplicate->reason.find(real->file), std::string::npos) << duplicate->reason;
    // (No "code never ran" check here: other tests load this plugin in the same process.)
    EXPECT_EQ(measureOf(registry.createClassifier("classifiers.sam")), SimilarityMeasure::Sam);
}

TEST(PluginRegistry, FirstFolderOnTheSearchPathWins) {
    const PluginRegistry registry({kTestPluginDir, kBuildPluginDir});
    const PluginRecord* real = recordByFile(registry, "spectramap_classifier_sam");
    const PluginRecord* duplicate = recordByFile(registry, "duplicate");
    ASSERT_NE(real, nullptr);
    ASSERT_NE(duplicate, nullptr);
    EXPECT_EQ(duplicate->status, PluginStatus::Loaded);
    EXPECT_EQ(real->status, PluginStatus::Rejected);
    EXPECT_NE(real->reason.find(duplicate->file), std::string::npos) << real->reason;
    EXPECT_EQ(registry.loadedRecord("classifiers.sam").version, "0.0.1");
    // A plugin whose factory returns null is an error, never a null classifier handed on.
    const std::string message = errorOf([&] { registry.createClassifier("classifiers.sam"); });
    EXPECT_NE(message.find("returned no classifier"), std::string::npos) << message;
}

TEST(PluginRegistry, FileThatIsNotAPluginIsRecordedAsFailed) {
    const QTemporaryDir temp;
    ASSERT_TRUE(temp.isValid());
    const fs::path folder = temp.path().toStdString();
    std::ofstream(folder / "libjunk.so") << "this is not a shared library\n";
    std::ofstream(folder / "notes.txt") << "not a library name: ignored\n";
    const PluginRegistry registry({folder});
    ASSERT_EQ(registry.records().size(), 1u);
    const PluginRecord& record = registry.records().front();
    EXPECT_EQ(fs::path(record.file).filename(), "libjunk.so");
    EXPECT_TRUE(fs::path(record.file).is_absolute());
    EXPECT_EQ(record.status, PluginStatus::Failed);
    EXPECT_NE(record.reason.find("not a Qt plugin"), std::string::npos) << record.reason;
    EXPECT_TRUE(record.id.empty());
    EXPECT_TRUE(registry.loadedIds().empty());
}

// A plugin whose constructor throws is recorded as failed with its message; the others still load.
TEST(PluginRegistry, ConstructorThatThrowsIsRecordedAsFailed) {
    const PluginRegistry registry({kTestThrowingPluginDir, kBuildPluginDir});
    const PluginRecord* record = recordByFile(registry, "throwingctor");
    ASSERT_NE(record, nullptr);
    EXPECT_EQ(record->status, PluginStatus::Failed);
    EXPECT_TRUE(test::contains(record->reason, "its constructor threw: test plugin: no licence found"));
    EXPECT_TRUE(registry.isLoaded("classifiers.sam"));
    EXPECT_TRUE(test::contains(test::errorOf([&] { registry.createClassifier("classifiers.throwingctor"); }),
                               "no licence found"));
}

TEST(PluginRegistry, FactoryThatThrowsBecomesAnErrorNamingThePlugin) {
    const PluginRegistry registry({kTestThrowingPluginDir});
    ASSERT_TRUE(registry.isLoaded("classifiers.throwingfactory"));
    EXPECT_TRUE(
        test::contains(test::errorOf([&] { registry.createClassifier("classifiers.throwingfactory"); }),
                       "classifier plugin 'classifiers.throwingfactory' failed to create its classifier: "
                       "test plugin: kernel initialisation failed"));
}

TEST(PluginRegistry, UnknownInterfaceIsRejected) {
    // A registry that knows no kinds at all: the generic path names the IID it did not recognise.
    const PluginRegistry registry({kBuildPluginDir}, {});
    ASSERT_FALSE(registry.records().empty());
    for (const auto& record : registry.records()) {
        EXPECT_EQ(record.status, PluginStatus::Rejected);
        const std::string iid = record.kind == "source" ? "org.spectramap.CameraSourcePlugin/4"
                                                        : "org.spectramap.ClassifierPlugin/2";
        EXPECT_NE(record.reason.find("unknown interface '" + iid + "'"), std::string::npos) << record.reason;
    }
}

TEST(PluginRegistry, MissingIdErrorListsWhatIsLoaded) {
    const PluginRegistry registry({kBuildPluginDir});
    const std::string message = errorOf([&] { registry.createClassifier("classifiers.nope"); });
    EXPECT_NE(message.find("no classifier plugin with id 'classifiers.nope' (loaded: classifiers.euclidean, "
                           "classifiers.sam, classifiers.scm, classifiers.sid)"),
              std::string::npos)
        << message;
    EXPECT_NE(errorOf([&] { registry.classifierThreshold("classifiers.nope"); }).find("no classifier plugin"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { registry.loadedRecord("x.y"); }).find("no plugin with id 'x.y'"),
              std::string::npos);
}

TEST(PluginRegistry, EmptyRegistryErrorNamesTheSearchPath) {
    const PluginRegistry registry({"/nonexistent/spectramap/plugins"});
    EXPECT_TRUE(registry.records().empty());
    const std::string message = errorOf([&] { registry.createClassifier("classifiers.sid"); });
    EXPECT_NE(message.find("no classifier plugin with id 'classifiers.sid' (loaded: none; searched: "
                           "/nonexistent/spectramap/plugins)"),
              std::string::npos)
        << message;
}

TEST(PluginRegistry, DefaultSearchPathPutsTheEnvironmentFirst) {
    const ScopedEnv env("SPECTRAMAP_PLUGIN_PATH", "/first:/second::");
    const auto path = PluginRegistry::defaultSearchPath();
    ASSERT_EQ(path.size(), 4u);
    EXPECT_EQ(path[0], "/first");
    EXPECT_EQ(path[1], "/second");
    EXPECT_EQ(path[2], fs::path(SPECTRAMAP_PLUGIN_BUILD_DIR));
    EXPECT_EQ(path[3], fs::path(SPECTRAMAP_PLUGIN_INSTALL_DIR));
}

TEST(PluginRegistry, FindsClassifiersByIdOrShortName) {
    const PluginRegistry registry({kBuildPluginDir});
    EXPECT_EQ(registry.findClassifier("classifiers.sid"), "classifiers.sid");
    EXPECT_EQ(registry.findClassifier("SAM"), "classifiers.sam");
    EXPECT_EQ(registry.findClassifier("euclidean"), "classifiers.euclidean");
    EXPECT_EQ(registry.findClassifier("cosine"), std::nullopt);
    EXPECT_EQ(registry.findClassifier("sources.replay"), std::nullopt) << "not a classifier";
    EXPECT_EQ(registry.findClassifier("replay"), std::nullopt) << "not a classifier";
    EXPECT_EQ(PluginRegistry::shortName("classifiers.scm"), "scm");
    EXPECT_EQ(pluginStatusName(PluginStatus::Rejected), "rejected");
}

TEST(PluginKindTest, SplitsTheVersionOffTheIid) {
    std::string name;
    int version = -1;
    splitPluginIid("org.spectramap.ClassifierPlugin/12", name, version);
    EXPECT_EQ(name, "org.spectramap.ClassifierPlugin");
    EXPECT_EQ(version, 12);
    splitPluginIid("org.example.NoVersion", name, version);
    EXPECT_EQ(name, "org.example.NoVersion");
    EXPECT_EQ(version, 0);
    splitPluginIid("org.example/beta", name, version);
    EXPECT_EQ(name, "org.example/beta");
    EXPECT_EQ(version, 0);

    const PluginKind kind = PluginKind::of<ClassifierPlugin>();
    EXPECT_EQ(kind.name, "classifier");
    EXPECT_EQ(kind.iid, "org.spectramap.ClassifierPlugin/2");
    EXPECT_EQ(kind.apiVersion, 2);
}

// --- Metadata validation on JSON
// ----------------------------------------------------------------------------

const char* kValidClassifier = R"({
    "id": "classifiers.test", "name": "Test", "version": "1.2.3", "apiVersion": 1, "kind": "classifier",
    "threshold": {"unit": "rad", "min": 0, "max": 1.5, "default": 0.2, "description": "angle"}
})";

// kValidClassifier with one top-level key replaced (or removed when value is empty).
QByteArray withKey(const char* key, const char* jsonValue) {
    QJsonObject object = QJsonDocument::fromJson(kValidClassifier).object();
    if (*jsonValue) {
        object[key] = QJsonDocument::fromJson(QByteArray("[") + jsonValue + "]").array().at(0);
    } else {
        object.remove(key);
    }
    return QJsonDocument(object).toJson();
}

std::string metadataError(const QByteArray& json) {
    return errorOf([&] { parsePluginMetadata(json); });
}

TEST(PluginMetadata, ParsesAValidClassifier) {
    const PluginMetadata meta = parsePluginMetadata(QByteArray(kValidClassifier));
    EXPECT_EQ(meta.id, "classifiers.test");
    EXPECT_EQ(meta.name, "Test");
    EXPECT_EQ(meta.version, "1.2.3");
    EXPECT_EQ(meta.apiVersion, 1);
    EXPECT_EQ(meta.kind, "classifier");
    ASSERT_TRUE(meta.threshold.has_value());
    EXPECT_EQ(meta.threshold->unit, "rad");
    EXPECT_EQ(meta.threshold->displayUnit, "rad") << "displayUnit defaults to unit";
    EXPECT_DOUBLE_EQ(meta.threshold->max, 1.5);
    EXPECT_DOUBLE_EQ(meta.threshold->defaultValue, 0.2);
}

TEST(PluginMetadata, OtherKindsNeedNoThreshold) {
    const PluginMetadata meta = parsePluginMetadata(
        QByteArray(R"({"id": "sources.replay", "name": "Replay", "version": "1.0", "apiVersion": 1,)"
                   R"( "kind": "source"})"));
    EXPECT_EQ(meta.kind, "source");
    EXPECT_FALSE(meta.threshold.has_value());
}

TEST(PluginMetadata, CarriesItsOwnTranslations) {
    const PluginMetadata meta = parsePluginMetadata(QByteArray(
        R"({"id": "sources.replay", "name": "File replay", "name[de]": "Dateiwiedergabe", "version": "1.0",)"
        R"( "apiVersion": 1, "kind": "source", "description": "Replays", "description[es]": "Reproduce",)"
        R"( "description[pt_BR]": "Reproduz"})"));
    EXPECT_EQ(meta.nameTranslations, (Translations{{"de", "Dateiwiedergabe"}}));
    EXPECT_EQ(translated(meta.name, meta.nameTranslations, "de_DE"), "Dateiwiedergabe");  // language part
    EXPECT_EQ(translated(meta.name, meta.nameTranslations, "es_ES"), "File replay");      // none: as spelt
    EXPECT_EQ(translated(meta.description, meta.descriptionTranslations, "pt_BR"), "Reproduz");
    EXPECT_EQ(translated(meta.description, meta.descriptionTranslations, "pt_PT"), "Replays");
    // A bad locale or an empty text is reported, naming the key.
    const std::string message = metadataError(
        R"({"id": "sources.replay", "name": "Replay", "name[German]": "Wiedergabe", "name[de]": "",)"
        R"( "version": "1.0", "apiVersion": 1, "kind": "source"})");
    EXPECT_TRUE(test::contains(message, "'name[German]'")) << message;
    EXPECT_TRUE(test::contains(message, "'name[de]' must be a non-empty string")) << message;
}

TEST(PluginRegistry, BuiltInPluginsCarryGermanAndSpanishNames) {
    const PluginRegistry registry({kBuildPluginDir});
    for (const std::string& id : registry.loadedIds("classifier")) {
        const PluginRecord& record = registry.loadedRecord(id);
        for (const char* language : {"de", "es"}) {
            EXPECT_EQ(record.nameTranslations.count(language), 1u) << id << " " << language;
            EXPECT_EQ(record.descriptionTranslations.count(language), 1u) << id << " " << language;
            ASSERT_TRUE(record.threshold);
            EXPECT_EQ(record.threshold->descriptionTranslations.count(language), 1u) << id << " " << language;
        }
    }
    if (registry.isLoaded("sources.replay")) {
        EXPECT_EQ(translated("", registry.loadedRecord("sources.replay").nameTranslations, "de"),
                  "Dateiwiedergabe");
    }
}

TEST(PluginMetadata, MissingApiVersion) {
    const std::string message = metadataError(withKey("apiVersion", ""));
    EXPECT_NE(message.find("invalid plugin metadata: missing 'apiVersion'"), std::string::npos) << message;
}

TEST(PluginMetadata, ApiVersionMustBeAPositiveInteger) {
    for (const char* bad : {"\"1\"", "1.5", "0", "-3", "true"}) {
        const std::string message = metadataError(withKey("apiVersion", bad));
        EXPECT_NE(message.find("'apiVersion' must be a positive integer"), std::string::npos)
            << bad << ": " << message;
    }
}

TEST(PluginMetadata, BadIds) {
    for (const char* bad : {"\"Sam\"", "\"sam\"", "\"classifiers.\"", "\"classifiers.Sam\"",
                            "\"classifiers..sam\"", "\"classifiers.s am\"", "\"1classifiers.sam\""}) {
        const std::string message = metadataError(withKey("id", bad));
        EXPECT_NE(message.find("is not a dotted lower-case id like 'classifiers.sam'"), std::string::npos)
            << bad << ": " << message;
    }
    EXPECT_NE(metadataError(withKey("id", "\"sources.sam\"")).find("must start with 'classifiers.'"),
              std::string::npos);
    EXPECT_NE(metadataError(withKey("id", "42")).find("'id' must be a string, not a number"),
              std::string::npos);
    EXPECT_TRUE(isValidPluginId("classifiers.sam_v2"));
    EXPECT_TRUE(isValidPluginId("sources.cuvis.ultris"));
}

TEST(PluginMetadata, ReportsEveryProblemAtOnce) {
    QJsonObject object = QJsonDocument::fromJson(kValidClassifier).object();
    object["id"] = "Bad Id";
    object.remove("apiVersion");
    object.remove("name");
    const std::string message = metadataError(QJsonDocument(object).toJson());
    EXPECT_NE(message.find("missing 'name'"), std::string::npos) << message;
    EXPECT_NE(message.find("missing 'apiVersion'"), std::string::npos) << message;
    EXPECT_NE(message.find("id 'Bad Id'"), std::string::npos) << message;
}

TEST(PluginMetadata, VersionAndKind) {
    EXPECT_NE(metadataError(withKey("version", "\"one\"")).find("version 'one' is not like '1.0.0'"),
              std::string::npos);
    EXPECT_NE(metadataError(withKey("version", "\"\"")).find("'version' is empty"), std::string::npos);
    EXPECT_NE(metadataError(withKey("kind", "")).find("missing 'kind'"), std::string::npos);
    EXPECT_NO_THROW(parsePluginMetadata(withKey("version", "\"2.0.0-beta.1\"")));
}

TEST(PluginMetadata, ClassifierThresholdIsValidated) {
    EXPECT_NE(metadataError(withKey("threshold", "")).find("missing 'threshold'"), std::string::npos);
    EXPECT_NE(metadataError(withKey("threshold", "3")).find("'threshold' must be an object"),
              std::string::npos);
    const auto thresholdError = [](const char* threshold) {
        return metadataError(withKey("threshold", threshold));
    };
    EXPECT_NE(thresholdError(R"({"unit": "rad", "min": 0, "max": 1, "description": "x"})")
                  .find("missing 'threshold.default'"),
              std::string::npos);
    EXPECT_NE(thresholdError(R"({"unit": "rad", "min": 0, "max": 1, "default": 2, "description": "x"})")
                  .find("'threshold.default' (2) is outside min..max"),
              std::string::npos);
    EXPECT_NE(thresholdError(R"({"unit": "rad", "min": 1, "max": 1, "default": 1, "description": "x"})")
                  .find("'threshold.min' (1) must be below 'threshold.max' (1)"),
              std::string::npos);
    EXPECT_NE(thresholdError(R"({"unit": "nats", "displayUnit": "deg", "min": 0, "max": 1, "default": 0,
                                  "description": "x"})")
                  .find("cannot be converted from unit 'nats'"),
              std::string::npos);
    EXPECT_NE(thresholdError(R"({"unit": "rad", "min": "0", "max": 1, "default": 0, "description": "x"})")
                  .find("'threshold.min' must be a number, not a string"),
              std::string::npos);
    EXPECT_NE(thresholdError(R"({"min": 0, "max": 1, "default": 0})").find("missing 'threshold.unit'"),
              std::string::npos);
}

TEST(PluginMetadata, SyntaxAndShapeErrors) {
    EXPECT_NE(metadataError("{\"id\": ").find("JSON syntax error at offset"), std::string::npos);
    EXPECT_NE(metadataError("[1, 2]").find("top level must be an object"), std::string::npos);
    EXPECT_NE(metadataError("{}").find("empty"), std::string::npos);
}

// --- Source options: declared in the metadata, checked by the host ---------------------------------------

const char* kSourceWithOptions = R"({
    "id": "sources.test", "name": "Test", "version": "1.0", "apiVersion": 2, "kind": "source",
    "options": [
        {"key": "integration-ms", "type": "number", "unit": "ms", "min": 0, "max": 100, "default": 10,
         "targets": ["camera", "simulated-camera"],
         "description": "Integration time.", "description[de]": "Belichtungszeit."},
        {"key": "mode", "type": "choice", "values": ["a", "b"], "default": "a", "description": "Mode."},
        {"key": "frames", "type": "integer", "description": "Frame count."},
        {"key": "mirror", "type": "bool", "default": false, "description": "Mirror."},
        {"key": "dir", "type": "folder", "description": "A folder."}
    ]})";

TEST(SourceOptions, AreParsedFromTheMetadata) {
    const PluginMetadata meta = parsePluginMetadata(QByteArray(kSourceWithOptions));
    ASSERT_EQ(meta.sourceOptions.size(), 5u);
    const SourceOptionInfo& time = meta.sourceOptions[0];
    EXPECT_EQ(time.key, "integration-ms");
    EXPECT_EQ(time.type, SourceOptionInfo::Type::Number);
    EXPECT_EQ(time.unit, "ms");
    EXPECT_EQ(time.min, 0.0);
    EXPECT_EQ(time.max, 100.0);
    EXPECT_EQ(time.defaultValue, "10");
    EXPECT_EQ(time.descriptionTranslations.at("de"), "Belichtungszeit.");
    EXPECT_EQ(meta.sourceOptions[1].allowedValues, (std::vector<std::string>{"a", "b"}));
    EXPECT_EQ(meta.sourceOptions[2].defaultValue, std::nullopt);
    EXPECT_EQ(meta.sourceOptions[3].defaultValue, "false");
    EXPECT_EQ(meta.sourceOptions[4].type, SourceOptionInfo::Type::Folder);
    EXPECT_TRUE(isFileSystemOption(meta.sourceOptions[4]));
    EXPECT_FALSE(isFileSystemOption(meta.sourceOptions[2]));
    using T = SourceRequest::Target;
    EXPECT_EQ(time.targets, (std::vector<T>{T::Camera, T::SimulatedCamera}));
    EXPECT_TRUE(meta.sourceOptions[1].targets.empty()) << "no 'targets': every target";
    EXPECT_FALSE(sourceOptionAppliesTo(time, T::Recording));
    EXPECT_TRUE(sourceOptionAppliesTo(time, T::SimulatedCamera));
    EXPECT_TRUE(sourceOptionAppliesTo(meta.sourceOptions[1], T::Recording));
    std::vector<std::string> recordingKeys;
    for (const SourceOptionInfo& o : sourceOptionsFor(meta.sourceOptions, T::Recording))
        recordingKeys.push_back(o.key);
    EXPECT_EQ(recordingKeys, (std::vector<std::string>{"mode", "frames", "mirror", "dir"}));
    EXPECT_EQ(sourceOptionsFor(meta.sourceOptions, T::Camera).size(), 5u);
}

TEST(SourceOptions, BadDeclarationsAreRejected) {
    const auto error = [](const char* options) {
        return errorOf([&] {
            parsePluginMetadata(QByteArray(R"({"id": "sources.t", "name": "T", "version": "1.0",
                "apiVersion": 2, "kind": "source", "options": )") +
                                options + "}");
        });
    };
    EXPECT_NE(error(R"({"key": "x"})").find("'options' must be an array"), std::string::npos);
    EXPECT_NE(
        error(R"([{"key": "Gain", "type": "number", "description": "x"}])").find("is not a lower-case key"),
        std::string::npos);
    EXPECT_NE(
        error(R"([{"key": "gain", "type": "float", "description": "x"}])").find("'type' is string, path"),
        std::string::npos);
    EXPECT_NE(
        error(R"([{"key": "m", "type": "choice", "values": ["a"], "default": "c", "description": "x"}])")
            .find("option 'm': its default 'c' is one of a"),
        std::string::npos);
    EXPECT_NE(error(R"([{"key": "g", "type": "number", "max": 1, "default": 5, "description": "x"}])")
                  .find("its default '5' must be at most"),
              std::string::npos);
    EXPECT_NE(error(R"([{"key": "g", "type": "number"}])").find("option 'g': missing 'description'"),
              std::string::npos);
    EXPECT_NE(error(R"([{"key": "g", "type": "path", "description": "x"},
                        {"key": "g", "type": "path", "description": "y"}])")
                  .find("duplicate option 'g'"),
              std::string::npos);
    EXPECT_NE(error(R"([{"key": "g", "type": "path", "targets": ["drone"], "description": "x"}])")
                  .find("option 'g': 'targets' lists recording, camera or simulated-camera, not 'drone'"),
              std::string::npos);
    EXPECT_NE(error(R"([{"key": "g", "type": "path", "targets": [], "description": "x"}])")
                  .find("option 'g': 'targets' lists recording, camera or simulated-camera (leave it out"),
              std::string::npos);
    EXPECT_NE(error(R"([{"key": "g", "type": "path", "targets": "camera", "description": "x"}])")
                  .find("option 'g': 'targets' lists"),
              std::string::npos);
}

TEST(SourceOptions, ValuesAreCheckedAndDefaultsFilledIn) {
    const std::vector<SourceOptionInfo> declared =
        parsePluginMetadata(QByteArray(kSourceWithOptions)).sourceOptions;
    using T = SourceRequest::Target;
    const SourceOptions resolved =
        resolveSourceOptions(declared, {{"frames", "3"}, {"dir", "/tmp/x"}}, T::Camera);
    EXPECT_EQ(resolved, (SourceOptions{{"integration-ms", "10"},
                                       {"mode", "a"},
                                       {"frames", "3"},
                                       {"mirror", "false"},
                                       {"dir", "/tmp/x"}}));
    EXPECT_EQ(sourceOptionNumber(resolved, "integration-ms"), 10.0);
    EXPECT_FALSE(sourceOptionIsSet(resolveSourceOptions(declared, {}, T::Camera), "frames"))
        << "no default: unset";
    // A recording gets the defaults of what applies to it only: no integration time.
    EXPECT_EQ(resolveSourceOptions(declared, {}, T::Recording),
              (SourceOptions{{"mode", "a"}, {"mirror", "false"}}));

    const std::string message = errorOf([&] {
        resolveSourceOptions(
            declared,
            {{"gain", "2"}, {"integration-ms", "200"}, {"frames", "2.5"}, {"mode", "c"}, {"mirror", "yes"}},
            T::Camera);
    });
    EXPECT_NE(message.find("unknown option 'gain' (it takes: integration-ms, mode, frames, mirror, dir)"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("option 'integration-ms' must be at most 100"), std::string::npos) << message;
    EXPECT_NE(message.find("option 'frames' wants a whole number, not '2.5'"), std::string::npos) << message;
    EXPECT_NE(message.find("option 'mode' is one of a, b, not 'c'"), std::string::npos) << message;
    EXPECT_NE(message.find("option 'mirror' is true or false, not 'yes'"), std::string::npos) << message;
    EXPECT_NE(errorOf([&] {
                  resolveSourceOptions({}, {{"x", "1"}}, T::Recording);
              }).find("(it takes: none)"),
              std::string::npos);

    // An option for a camera given to a recording is refused, not ignored; "it takes" lists what applies.
    const std::string forCamera = errorOf([&] {
        resolveSourceOptions(declared, {{"integration-ms", "20"}, {"gain", "1"}}, T::Recording);
    });
    EXPECT_NE(forCamera.find("option 'integration-ms' is not for a recording (only for: camera, "
                             "simulated-camera)"),
              std::string::npos)
        << forCamera;
    EXPECT_NE(forCamera.find("unknown option 'gain' (it takes: mode, frames, mirror, dir)"),
              std::string::npos)
        << forCamera;
}

TEST(SourceOptions, TheRegistryRefusesAnUndeclaredOptionBeforeTheSourceOpens) {
    const PluginRegistry registry({kBuildPluginDir});
    ASSERT_TRUE(registry.isLoaded("sources.replay"));
    SourceRequest request;
    request.path = "/nonexistent/flight.json";
    request.options["gain"] = "2";
    EXPECT_NE(errorOf([&] {
                  registry.openSource("sources.replay", request);
              }).find("source plugin 'sources.replay': unknown option 'gain' (it takes: none)"),
              std::string::npos);
}

}  // namespace
}  // namespace spectramap
