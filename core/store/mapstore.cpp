#include "store/mapstore.h"

#include <fcntl.h>
#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <set>

#include "export/mapexport.h"
#include "util/error.h"
#include "util/gdalsupport.h"
#include "util/utctime.h"

namespace spectramap {

namespace fs = std::filesystem;

namespace {

// A store's error: the store named, its password hidden (GDAL's messages may quote the string).
[[noreturn]] void throwStoreError(const std::string& displayName, const std::string& problem) {
    throw Error(redactPassword(displayName) + ": " + redactPassword(problem));
}

struct FieldSpec {
    const char* name;
    OGRFieldType type;
    bool unique = false;
};

struct LayerSpec {
    const char* name;
    OGRwkbGeometryType geometry;
    std::vector<FieldSpec> fields;
};

std::vector<FieldSpec> withFlightId(const std::vector<MapFieldSpec>& fields) {
    std::vector<FieldSpec> out{{"flight_id", OFTString}};
    for (const MapFieldSpec& f : fields) out.push_back({f.name, f.type});
    return out;
}

// The schema: flight_id first in every layer, then the fields of a map GeoPackage (mapexport.h).
const std::vector<LayerSpec>& storeLayers() {
    static const std::vector<LayerSpec> layers{
        {kStoreFlightsLayer,
         wkbMultiPolygon,
         {{"flight_id", OFTString, true},
          {"name", OFTString},
          {"start_utc", OFTString},
          {"end_utc", OFTString},
          {"n_frames", OFTInteger},
          {"library", OFTString},
          {"library_sha256", OFTString},
          {"classifier", OFTString},
          {"threshold", OFTReal},
          {"version", OFTString},
          {"processed_by", OFTString},
          {"processed_at", OFTString}}},
        {kMapFeaturesLayer, wkbMultiPolygon, withFlightId(mapFeatureFields())},
        {kMapFootprintsLayer, wkbPolygon, withFlightId(mapFootprintFields())},
        {kStoreLatestLayer,
         wkbMultiPolygon,
         {{"flight_id", OFTString},
          {"class_id", OFTInteger},
          {"class_name", OFTString},
          {"colour", OFTString},
          {"area_m2", OFTReal}}},
        {kStoreChangesLayer,
         wkbMultiPolygon,
         {{"flight_id", OFTString},
          {"from_flight", OFTString},
          {"to_flight", OFTString},
          {"from_id", OFTInteger},
          {"from_class", OFTString},
          {"to_id", OFTInteger},
          {"to_class", OFTString},
          {"area_m2", OFTReal}}},
    };
    return layers;
}

int epsgOf(const OGRSpatialReference* srs) {
    const char* code = srs ? srs->GetAuthorityCode(nullptr) : nullptr;
    return code ? std::atoi(code) : 0;
}

std::string flightFilter(const std::string& flightId) {
    checkFlightId(flightId);  // quotes and the like cannot reach the filter
    return "flight_id = '" + flightId + "'";
}

OGRMultiPolygon multiPolygonOf(const OGRGeometry* g) {
    return polygonParts(g, 0);
}

}  // namespace

// One open dataset; for a write, the lock held and the transaction open until commit() (or rolled back
// when destroyed without it).
class MapStore::Session {
  public:
    Session(std::string displayName, gdal::DatasetPtr ds, int lockFd, bool transaction)
        : displayName_(std::move(displayName)),
          ds_(std::move(ds)),
          lockFd_(lockFd),
          transaction_(transaction) {}
    ~Session() {
        if (transaction_) ds_->RollbackTransaction();
        ds_.reset();
        if (lockFd_ >= 0) ::close(lockFd_);  // drops the flock
    }
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;

    GDALDataset* ds() { return ds_.get(); }
    const std::string& name() const { return displayName_; }

    void commit() {
        if (!transaction_) return;
        // The layers' bookkeeping (a GeoPackage's feature counts and extents) goes into the same
        // transaction; GDAL would otherwise write it on close, in commits of its own after ours.
        ds_->FlushCache(false);
        transaction_ = false;
        if (ds_->CommitTransaction() != OGRERR_NONE)
            throwStoreError(displayName_, gdal::lastError("the transaction did not commit"));
    }

    OGRLayer* layer(const char* name, bool required = true) {
        OGRLayer* l = ds_->GetLayerByName(name);
        if (!l && required && std::string(name) != kMapFeaturesLayer) layer(kMapFeaturesLayer, false);
        if (!l && required)
            throwStoreError(displayName_, std::string("not a Spectramap map store (no layer \"") + name +
                                              "\"; publish a flight into it first)");
        if (l && l->GetLayerDefn()->GetFieldIndex("flight_id") < 0)
            throwStoreError(displayName_, std::string("the layer \"") + name +
                                              "\" has no flight_id: a single flight's map, not a map store "
                                              "(publish it into a store with `publish --map`)");
        return l;
    }

    // The layers the store lacks, created in the map CRS; the CRS of an existing store checked.
    void ensureLayers(int epsg) {
        OGRSpatialReference srs;
        if (srs.importFromEPSG(epsg) != OGRERR_NONE) throwStoreError(displayName_, "unknown CRS");
        srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
        for (const LayerSpec& spec : storeLayers()) {
            if (OGRLayer* existing = layer(spec.name, false)) {
                const int stored = epsgOf(existing->GetSpatialRef());
                if (stored != epsg)
                    throwStoreError(displayName_, "the store's map CRS is EPSG:" + std::to_string(stored) +
                                                      ", the flight's EPSG:" + std::to_string(epsg) +
                                                      " (one store holds one UTM zone)");
                continue;
            }
            // The same column names in both back ends (OGR's defaults differ: geom/fid vs
            // wkb_geometry/ogc_fid).
            const char* options[] = {"GEOMETRY_NAME=geom", "FID=fid", nullptr};
            OGRLayer* created = ds_->CreateLayer(spec.name, &srs, spec.geometry, const_cast<char**>(options));
            if (!created)
                throwStoreError(displayName_,
                                gdal::lastError(std::string("cannot create the layer ") + spec.name));
            for (const FieldSpec& f : spec.fields) {
                OGRFieldDefn field(f.name, f.type);
                field.SetUnique(f.unique);
                if (created->CreateField(&field) != OGRERR_NONE)
                    throwStoreError(displayName_,
                                    gdal::lastError(std::string("cannot create the field ") + f.name));
            }
        }
    }

    // Deletes the rows matching an attribute filter (all rows for an empty one); returns how many.
    int deleteWhere(OGRLayer* l, const std::string& filter) {
        std::vector<GIntBig> fids;
        l->SetAttributeFilter(filter.empty() ? nullptr : filter.c_str());
        l->ResetReading();
        while (std::unique_ptr<OGRFeature> f{l->GetNextFeature()}) fids.push_back(f->GetFID());
        l->SetAttributeFilter(nullptr);
        for (GIntBig fid : fids)
            if (l->DeleteFeature(fid) != OGRERR_NONE)
                throwStoreError(displayName_,
                                gdal::lastError(std::string("cannot delete from ") + l->GetName()));
        return static_cast<int>(fids.size());
    }

    void insert(OGRLayer* l, OGRFeature& feature) {
        if (l->CreateFeature(&feature) != OGRERR_NONE)
            throwStoreError(displayName_, gdal::lastError(std::string("cannot write to ") + l->GetName()));
    }

    // Every flight with its coverage and features, for the across-flights layers.
    std::vector<FlightGeometry> flightGeometries() {
        std::map<std::string, FlightGeometry> byId;
        OGRLayer* flights = layer(kStoreFlightsLayer);
        flights->ResetReading();
        while (std::unique_ptr<OGRFeature> f{flights->GetNextFeature()}) {
            FlightGeometry& g = byId[f->GetFieldAsString("flight_id")];
            g.flightId = f->GetFieldAsString("flight_id");
            g.endUtcMs = parseUtcTime(f->GetFieldAsString("end_utc")).value_or(0);
            g.coverage = multiPolygonOf(f->GetGeometryRef());
        }
        OGRLayer* features = layer(kMapFeaturesLayer);
        features->ResetReading();
        while (std::unique_ptr<OGRFeature> f{features->GetNextFeature()}) {
            auto it = byId.find(f->GetFieldAsString("flight_id"));
            if (it == byId.end()) continue;
            it->second.features.push_back({f->GetFieldAsInteger("class_id"),
                                           f->GetFieldAsString("class_name"), f->GetFieldAsString("colour"),
                                           multiPolygonOf(f->GetGeometryRef())});
        }
        std::vector<FlightGeometry> out;
        for (auto& [id, g] : byId) out.push_back(std::move(g));
        return out;
    }

    // latest and changes from the flights as they now are.
    void refreshAcrossFlights() {
        const std::vector<FlightGeometry> flights = flightGeometries();
        OGRLayer* latest = layer(kStoreLatestLayer);
        deleteWhere(latest, "");
        for (const LatestPart& p : latestParts(flights)) {
            OGRFeature row(latest->GetLayerDefn());
            row.SetField("flight_id", p.flightId.c_str());
            row.SetField("class_id", p.part.classId);
            row.SetField("class_name", p.part.className.c_str());
            row.SetField("colour", p.part.colour.c_str());
            row.SetField("area_m2", p.areaM2);
            row.SetGeometry(&p.part.geometry);
            insert(latest, row);
        }
        OGRLayer* changes = layer(kStoreChangesLayer);
        deleteWhere(changes, "");
        for (const ClassChange& c : consecutiveChanges(flights)) writeChange(changes, c);
    }

    void writeChange(OGRLayer* changes, const ClassChange& c) {
        OGRFeature row(changes->GetLayerDefn());
        row.SetField("flight_id", c.toFlight.c_str());
        row.SetField("from_flight", c.fromFlight.c_str());
        row.SetField("to_flight", c.toFlight.c_str());
        row.SetField("from_id", c.fromClassId);
        row.SetField("from_class", c.fromClass.c_str());
        row.SetField("to_id", c.toClassId);
        row.SetField("to_class", c.toClass.c_str());
        row.SetField("area_m2", c.areaM2);
        row.SetGeometry(&c.geometry);
        insert(changes, row);
    }

    // The flights, oldest first, with their areas per class (MapStore::listFlights).
    std::vector<FlightSummary> flightSummaries() {
        std::map<std::string, FlightSummary> byId = flightRecords();
        OGRLayer* features = layer(kMapFeaturesLayer);
        features->ResetReading();
        features->SetIgnoredFields(std::vector<const char*>{"OGR_GEOMETRY", nullptr}.data());
        while (std::unique_ptr<OGRFeature> f{features->GetNextFeature()})
            countFeature(byId, f->GetFieldAsString("flight_id"), f->GetFieldAsString("class_name"),
                         f->GetFieldAsDouble("area_m2"));
        features->SetIgnoredFields(nullptr);
        return inEndOrder(std::move(byId));
    }

    // The flights layer's records by flight id, without their features' counts yet.
    std::map<std::string, FlightSummary> flightRecords() {
        std::map<std::string, FlightSummary> byId;
        OGRLayer* flights = layer(kStoreFlightsLayer);
        flights->ResetReading();
        while (std::unique_ptr<OGRFeature> f{flights->GetNextFeature()}) {
            FlightRecord r;
            r.flightId = f->GetFieldAsString("flight_id");
            r.name = f->GetFieldAsString("name");
            r.startUtcMs = parseUtcTime(f->GetFieldAsString("start_utc")).value_or(0);
            r.endUtcMs = parseUtcTime(f->GetFieldAsString("end_utc")).value_or(0);
            r.frameCount = f->GetFieldAsInteger("n_frames");
            r.libraryName = f->GetFieldAsString("library");
            r.librarySha256 = f->GetFieldAsString("library_sha256");
            r.classifier = f->GetFieldAsString("classifier");
            r.threshold = f->GetFieldAsDouble("threshold");
            r.spectramapVersion = f->GetFieldAsString("version");
            r.processedBy = f->GetFieldAsString("processed_by");
            r.processedAtUtcMs = parseUtcTime(f->GetFieldAsString("processed_at")).value_or(0);
            byId[r.flightId].record = r;
        }
        return byId;
    }
    // One feature into its flight's summary (a feature of no stored flight counts nowhere).
    static void countFeature(std::map<std::string, FlightSummary>& byId, const std::string& flightId,
                             const std::string& className, double areaM2) {
        auto it = byId.find(flightId);
        if (it == byId.end()) return;
        it->second.featureCount += 1;
        it->second.classAreasM2[className] += areaM2;
    }
    static std::vector<FlightSummary> inEndOrder(std::map<std::string, FlightSummary> byId) {
        std::vector<FlightSummary> out;
        for (auto& [id, s] : byId) out.push_back(std::move(s));
        std::stable_sort(out.begin(), out.end(), [](const FlightSummary& a, const FlightSummary& b) {
            return a.record.endUtcMs < b.record.endUtcMs;
        });
        return out;
    }

  private:
    std::string displayName_;
    gdal::DatasetPtr ds_;
    int lockFd_;
    bool transaction_;
};

namespace {

gdal::DatasetPtr openDataset(const std::string& name, const char* driver, bool update,
                             const std::string& displayName) {
    const char* drivers[] = {driver, nullptr};
    CPLErrorReset();
    gdal::DatasetPtr ds(GDALDataset::FromHandle(
        GDALOpenEx(name.c_str(), GDAL_OF_VECTOR | (update ? GDAL_OF_UPDATE : 0), drivers, nullptr, nullptr)));
    if (!ds) throwStoreError(displayName, gdal::lastError("cannot open the map store"));
    return ds;
}

class GeoPackageStore final : public MapStore {
  public:
    explicit GeoPackageStore(const std::string& path) : MapStore(StoreKind::GeoPackage, path) {
        const fs::path p(path);
        std::error_code ec;
        const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
        if (!fs::is_directory(dir, ec))
            throwStoreError(displayName_, "the folder " + dir.string() + " does not exist");
        if (fs::exists(p, ec)) {
            if (!fs::is_regular_file(p, ec)) throwStoreError(displayName_, "not a file");
        } else if (p.extension() != ".gpkg") {
            throwStoreError(displayName_, "a new GeoPackage store wants the extension .gpkg");
        }
    }

    void checkCanPublish() override {
        std::error_code ec;
        if (!fs::exists(store_, ec)) return;  // the publish creates it
        // Shared: waits while a writer holds the file (creating it, say), as a publish would.
        const int fd = lockFile(LOCK_SH);
        try {
            MapStore::checkCanPublish();
        } catch (...) {
            ::close(fd);
            throw;
        }
        ::close(fd);
    }

  protected:
    int lockFile(int operation) const {
        const std::string lockPath = store_ + ".lock";
        const int fd = ::open(lockPath.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
        if (fd < 0) throwStoreError(displayName_, "cannot open the lock file " + lockPath);
        if (::flock(fd, operation) != 0) {
            ::close(fd);
            throwStoreError(displayName_, "cannot lock " + lockPath);
        }
        return fd;
    }

    // Checked when opened, not before: a writer may be creating the file (under the lock) just then.
    void checkIsGeoPackage() const {
        if (!gdal::identifiedAs(store_, "GPKG"))
            throwStoreError(displayName_, "not a GeoPackage (a map store is a .gpkg file or PG:...)");
    }

    std::unique_ptr<Session> begin(bool write) override {
        // Readers wait for a commit in progress instead of failing with "database is locked".
        CPLConfigOptionSetter busy("OGR_SQLITE_PRAGMA",
                                   ("busy_timeout=" + std::to_string(kBusyTimeoutMs)).c_str(), false);
        const fs::path path(store_);
        if (!write) {
            std::error_code ec;
            if (!fs::exists(path, ec))
                throwStoreError(displayName_, "no such map store (publish a flight first)");
            // Opened for update even to read: after a writer was killed mid-transaction, SQLite rolls its
            // hot journal back on the next open, which a read-only connection refuses ("attempt to write a
            // readonly database"). A file this user may not write is read as it is.
            checkIsGeoPackage();
            const bool writable = ::access(store_.c_str(), W_OK) == 0;
            return std::make_unique<Session>(displayName_,
                                             openDataset(store_, "GPKG", writable, displayName_), -1, false);
        }
        // One writer at a time, for the whole write, schema creation included; the kernel drops the lock
        // when the process dies.
        const int fd = lockFile(LOCK_EX);
        try {
            std::error_code ec;
            gdal::DatasetPtr ds;
            if (!fs::exists(path, ec)) {
                GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GPKG");
                ds.reset(driver ? driver->Create(store_.c_str(), 0, 0, 0, GDT_Unknown, nullptr) : nullptr);
                if (!ds) throwStoreError(displayName_, gdal::lastError("cannot create the GeoPackage"));
            } else {
                checkIsGeoPackage();
                ds = openDataset(store_, "GPKG", true, displayName_);
            }
            if (ds->StartTransaction() != OGRERR_NONE)
                throwStoreError(displayName_, gdal::lastError("cannot begin a transaction"));
            return std::make_unique<Session>(displayName_, std::move(ds), fd, true);
        } catch (...) {
            ::close(fd);
            throw;
        }
    }
};

// The advisory lock's key: one for every Spectramap writer of a database ("SPMP").
constexpr long long kPublishLockKey = 0x53504d50;

class PostGisStore final : public MapStore {
  public:
    explicit PostGisStore(const std::string& connection) : MapStore(StoreKind::PostGis, connection) {
        // An unreachable host is an error in seconds, not after the TCP timeout (the string or the
        // environment may set its own).
        setenv("PGCONNECT_TIMEOUT", "10", 0);
        auto session = begin(false);  // unreachable servers and missing PostGIS are errors now
        (void)session;
    }

  protected:
    std::unique_ptr<Session> begin(bool write) override {
        gdal::DatasetPtr ds = openDataset(store_, "PostgreSQL", write, displayName_);
        // OGR would write geometries as bytea into a database without PostGIS: refuse it instead.
        if (OGRLayer* r = ds->ExecuteSQL("SELECT postgis_lib_version()", nullptr, nullptr)) {
            ds->ReleaseResultSet(r);
        } else {
            throwStoreError(displayName_, "the database has no PostGIS (CREATE EXTENSION postgis)");
        }
        if (!write) return std::make_unique<Session>(displayName_, std::move(ds), -1, false);
        if (ds->StartTransaction() != OGRERR_NONE)
            throwStoreError(displayName_, gdal::lastError("cannot begin a transaction"));
        auto session = std::make_unique<Session>(displayName_, std::move(ds), -1, true);
        // Held until the transaction ends (commit, rollback, or the connection dropped by a dead client).
        OGRLayer* r = session->ds()->ExecuteSQL(
            ("SELECT pg_advisory_xact_lock(" + std::to_string(kPublishLockKey) + ")::text AS locked").c_str(),
            nullptr, nullptr);
        if (!r) throwStoreError(displayName_, gdal::lastError("cannot take the writers' lock"));
        std::unique_ptr<OGRFeature> row(r->GetNextFeature());  // runs the statement
        session->ds()->ReleaseResultSet(r);
        return session;
    }
};

}  // namespace

MapStore::MapStore(StoreKind kind, std::string store)
    : kind_(kind), store_(std::move(store)), displayName_(redactPassword(store_)) {}

std::unique_ptr<MapStore> MapStore::open(const std::string& store) {
    gdal::ensureInitialised();
    if (store.empty()) throw Error("the map store is empty: give a .gpkg path or PG:...");
    if (storeKindOf(store) == StoreKind::PostGis) return std::make_unique<PostGisStore>(store);
    return std::make_unique<GeoPackageStore>(store);
}

void MapStore::checkCanPublish() {
    auto session = begin(false);
    session->layer(kMapFeaturesLayer, false);  // one without flight_id is refused
}

void MapStore::publishFlight(const FlightRecord& record, const SemanticMap& map) {
    checkFlightId(record.flightId);
    if (map.footprints().empty())
        throwStoreError(displayName_, "flight " + record.flightId + " has no frames");
    auto session = begin(true);
    session->ensureLayers(map.zone().epsg());
    const std::string filter = flightFilter(record.flightId);
    OGRLayer* flights = session->layer(kStoreFlightsLayer);
    OGRLayer* features = session->layer(kMapFeaturesLayer);
    OGRLayer* footprints = session->layer(kMapFootprintsLayer);
    for (OGRLayer* l : {features, footprints, flights}) session->deleteWhere(l, filter);

    std::vector<OGRPolygon> polygons;
    for (const MapFootprint& fp : map.footprints()) {
        OGRFeature row(footprints->GetLayerDefn());
        const OGRPolygon polygon = fp.polygon();
        row.SetField("flight_id", record.flightId.c_str());
        setMapFootprintFields(row, fp, polygon);
        row.SetGeometry(&polygon);
        session->insert(footprints, row);
        polygons.push_back(polygon);
    }
    for (const auto& [id, f] : map.features()) {
        OGRFeature row(features->GetLayerDefn());
        row.SetField("flight_id", record.flightId.c_str());
        setMapFeatureFields(row, f);
        row.SetGeometry(&f.geometry);
        session->insert(features, row);
    }
    std::vector<const OGRGeometry*> parts;
    for (const OGRPolygon& p : polygons) parts.push_back(&p);
    const OGRMultiPolygon coverage = unionOf(parts);
    OGRFeature row(flights->GetLayerDefn());
    row.SetField("flight_id", record.flightId.c_str());
    row.SetField("name", record.name.c_str());
    row.SetField("start_utc", formatUtcTime(record.startUtcMs).c_str());
    row.SetField("end_utc", formatUtcTime(record.endUtcMs).c_str());
    row.SetField("n_frames", record.frameCount);
    row.SetField("library", record.libraryName.c_str());
    row.SetField("library_sha256", record.librarySha256.c_str());
    row.SetField("classifier", record.classifier.c_str());
    row.SetField("threshold", record.threshold);
    row.SetField("version", record.spectramapVersion.c_str());
    row.SetField("processed_by", record.processedBy.c_str());
    row.SetField("processed_at", formatUtcTime(record.processedAtUtcMs).c_str());
    row.SetGeometry(&coverage);
    session->insert(flights, row);
    session->refreshAcrossFlights();
    session->commit();
}

void MapStore::removeFlight(const std::string& flightId) {
    const std::string filter = flightFilter(flightId);
    auto session = begin(true);
    OGRLayer* flights = session->layer(kStoreFlightsLayer);
    if (session->deleteWhere(flights, filter) == 0)
        throwStoreError(displayName_, "no flight \"" + flightId + "\" in the store");
    for (const char* name : {kMapFeaturesLayer, kMapFootprintsLayer})
        session->deleteWhere(session->layer(name), filter);
    session->refreshAcrossFlights();
    session->commit();
}

std::vector<FlightSummary> MapStore::listFlights() {
    auto session = begin(false);
    return session->flightSummaries();
}

std::map<std::string, double> MapStore::latestClassAreasM2() {
    auto session = begin(false);
    OGRLayer* latest = session->layer(kStoreLatestLayer);
    std::map<std::string, double> out;
    latest->ResetReading();
    while (std::unique_ptr<OGRFeature> f{latest->GetNextFeature()})
        out[f->GetFieldAsString("class_name")] += f->GetFieldAsDouble("area_m2");
    return out;
}

std::vector<ClassChange> MapStore::changesBetween(const std::string& older, const std::string& newer) {
    checkFlightId(older);
    checkFlightId(newer);
    auto session = begin(false);
    const std::vector<FlightGeometry> flights = session->flightGeometries();
    auto find = [&](const std::string& id) -> const FlightGeometry& {
        for (const FlightGeometry& f : flights)
            if (f.flightId == id) return f;
        throwStoreError(displayName_, "no flight \"" + id + "\" in the store");
    };
    return classChanges(find(older), find(newer));
}

StoreContents MapStore::readContents() {
    auto session = begin(false);
    StoreContents out;
    // One pass over the features: the summaries' counts and areas and the features themselves.
    std::map<std::string, FlightSummary> flights = session->flightRecords();
    OGRLayer* features = session->layer(kMapFeaturesLayer);
    out.epsg = epsgOf(features->GetSpatialRef());
    features->ResetReading();
    while (std::unique_ptr<OGRFeature> f{features->GetNextFeature()}) {
        out.features.push_back({f->GetFieldAsString("flight_id"), f->GetFieldAsInteger("class_id"),
                                f->GetFieldAsString("class_name"), f->GetFieldAsString("colour"),
                                f->GetFieldAsDouble("area_m2"), multiPolygonOf(f->GetGeometryRef())});
        const StoredFeature& added = out.features.back();
        Session::countFeature(flights, added.flightId, added.className, added.areaM2);
    }
    out.flights = Session::inEndOrder(std::move(flights));
    OGRLayer* footprints = session->layer(kMapFootprintsLayer);
    footprints->ResetReading();
    while (std::unique_ptr<OGRFeature> f{footprints->GetNextFeature()})
        out.footprints.push_back({f->GetFieldAsString("flight_id"), f->GetFieldAsInteger("frame_id"),
                                  multiPolygonOf(f->GetGeometryRef())});
    OGRLayer* latest = session->layer(kStoreLatestLayer);
    latest->ResetReading();
    while (std::unique_ptr<OGRFeature> f{latest->GetNextFeature()}) {
        LatestPart p;
        p.flightId = f->GetFieldAsString("flight_id");
        p.part = {f->GetFieldAsInteger("class_id"), f->GetFieldAsString("class_name"),
                  f->GetFieldAsString("colour"), multiPolygonOf(f->GetGeometryRef())};
        p.areaM2 = f->GetFieldAsDouble("area_m2");
        out.latest.push_back(std::move(p));
    }
    OGRLayer* changes = session->layer(kStoreChangesLayer);
    changes->ResetReading();
    while (std::unique_ptr<OGRFeature> f{changes->GetNextFeature()}) {
        ClassChange c;
        c.fromFlight = f->GetFieldAsString("from_flight");
        c.toFlight = f->GetFieldAsString("to_flight");
        c.fromClass = f->GetFieldAsString("from_class");
        c.toClass = f->GetFieldAsString("to_class");
        c.fromClassId = f->GetFieldAsInteger("from_id");
        c.toClassId = f->GetFieldAsInteger("to_id");
        c.geometry = multiPolygonOf(f->GetGeometryRef());
        c.areaM2 = f->GetFieldAsDouble("area_m2");
        out.changes.push_back(std::move(c));
    }
    return out;
}

}  // namespace spectramap
