#include "cube/userraster.h"

#include <cpl_minixml.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <fstream>
#include <memory>

#include "util/error.h"
#include "util/inputfile.h"

namespace fs = std::filesystem;

namespace spectramap {

namespace {

// The header GDAL's ENVI driver would use, in its order (x.img.hdr before x.hdr); a candidate that exists
// but is no regular file is an Error here, before anything opens (and blocks on) it.
std::optional<fs::path> enviHeaderBeside(const fs::path& data) {
    std::vector<fs::path> candidates{data.string() + ".hdr", data.string() + ".HDR"};
    if (data.has_extension())
        for (const char* ext : {".hdr", ".HDR"}) candidates.push_back(fs::path(data).replace_extension(ext));
    for (const fs::path& candidate : candidates)
        if (candidate != data && regularFileIfPresent(candidate)) return candidate;
    return std::nullopt;
}

// GDAL opens side files of its own (x.img.aux.xml, x.tfw, x.ovr, x.rpb, ...; with directory listing off it
// probes them by name). None may be a FIFO or device, which would block that open; folders it skips.
void refuseSpecialSideFiles(const fs::path& data) {
    const std::string stem = data.stem().string();
    std::error_code ec;
    for (fs::directory_iterator it(data.parent_path().empty() ? "." : data.parent_path(), ec), end;
         !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.size() <= stem.size() || name.compare(0, stem.size(), stem) != 0) continue;
        if (name[stem.size()] != '.' && name[stem.size()] != '_') continue;
        std::error_code typeError;
        if (!it->is_regular_file(typeError) && !it->is_directory(typeError)) requireRegularFile(it->path());
    }
}

// ENVI itself writes headers beside GeoTIFFs ("file type = TIFF"); GDAL reads those files as GeoTIFF.
bool startsLikeTiff(const fs::path& path) {
    char magic[4] = {};
    std::ifstream(path, std::ios::binary).read(magic, sizeof magic);
    const std::string bytes(magic, sizeof magic);
    return bytes == std::string("II*\0", 4) || bytes == std::string("MM\0*", 4) ||
           bytes == std::string("II+\0", 4) || bytes == std::string("MM\0+", 4);
}

std::atomic<bool> vrtAllowed{false};

bool isVrtSourceElement(const CPLXMLNode* node) {
    return node->eType == CXT_Element &&
           (EQUAL(node->pszValue, "SourceFilename") || EQUAL(node->pszValue, "SourceDataset"));
}

// Every file a VRT names, resolved as GDAL does (relativeToVRT="1": beside the VRT).
void collectVrtSources(const CPLXMLNode* node, const fs::path& vrt, std::vector<fs::path>& out) {
    for (; node; node = node->psNext) {
        if (isVrtSourceElement(node)) {
            const char* name = CPLGetXMLValue(node, nullptr, "");
            const bool relative = CPLTestBool(CPLGetXMLValue(node, "relativeToVRT", "0"));
            fs::path source(name);
            if (relative && !source.is_absolute() && !isGdalVirtualPath(source))
                source = vrt.parent_path() / source;
            out.push_back(source);
        }
        if (node->eType == CXT_Element) collectVrtSources(node->psChild, vrt, out);
    }
}

thread_local int vrtDepth = 0;  // VRTs being checked on this thread, bounded (a VRT naming itself)

struct VrtDepthGuard {
    VrtDepthGuard() { ++vrtDepth; }
    ~VrtDepthGuard() { --vrtDepth; }
};

// A VRT opened on purpose: each file it names passes the same gate as a user raster, opened and closed here
// before GDAL's VRT driver opens it with any driver.
void checkVrtSources(const fs::path& vrt) {
    constexpr int kMaxVrtDepth = 8;
    if (vrtDepth >= kMaxVrtDepth)
        throwFileError(
            vrt, "VRTs nested more than " + std::to_string(kMaxVrtDepth) + " deep (a VRT naming itself?)");
    std::unique_ptr<CPLXMLNode, void (*)(CPLXMLNode*)> tree(CPLParseXMLString(readUserFile(vrt).c_str()),
                                                            &CPLDestroyXMLNode);
    if (!tree) throwFileError(vrt, gdal::lastError("is not a readable VRT"));
    std::vector<fs::path> sources;
    collectVrtSources(tree.get(), vrt, sources);
    const VrtDepthGuard depth;
    for (const fs::path& source : sources) {
        try {
            openUserRaster(userRasterDataFile(source));
        } catch (const Error& e) {
            throw Error(vrt.string() + ": a source of this VRT is refused: " + e.what());
        }
    }
}

}  // namespace

void setUserVrtAllowed(bool allowed) {
    vrtAllowed = allowed;
}

bool userVrtAllowed() {
    if (vrtAllowed) return true;
    const char* env = std::getenv("SPECTRAMAP_ALLOW_VRT");
    return env && std::string(env) == "1";
}

// Anything but a folder counts as the data file, so that a FIFO there is refused by name when it is opened,
// not skipped.
fs::path userRasterDataFile(const fs::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    if (ext != ".hdr") return path;
    requireRegularFile(path);
    constexpr const char* kDataExtensions[] = {".img", ".dat", ".raw", ".bsq", ".bil", ".bip", ".sli", ""};
    std::string tried;
    for (const char* candidate : kDataExtensions) {
        auto data = path;
        data.replace_extension(candidate);
        std::error_code ec;
        if (fs::exists(data, ec) && !fs::is_directory(data, ec)) return data;
        tried += (tried.empty() ? "" : ", ") + data.filename().string();
    }
    throwFileError(path, "no data file beside this ENVI header (looked for " + tried + ")");
}

UserRaster openUserRaster(const fs::path& dataPath) {
    requireRegularFile(dataPath);
    refuseSpecialSideFiles(dataPath);
    UserRaster raster;
    std::vector<std::string> drivers{"GTiff"};
    if (const auto header = enviHeaderBeside(dataPath)) {
        const std::string text = readUserFile(*header);
        if (looksLikeEnviHeader(text) && !startsLikeTiff(dataPath)) {
            raster.envi = validateEnviCubeHeader(parseEnviHeaderText(text, *header), *header);
            checkEnviDataFileSize(*raster.envi, *header, dataPath);
            raster.header = *header;
            drivers = {"ENVI"};
        }
    }
    const bool vrt = !raster.envi && gdal::identifiedAs(dataPath, "VRT");
    if (vrt && userVrtAllowed()) {
        checkVrtSources(dataPath);
        drivers = {"VRT"};
    }
    raster.dataset = gdal::openReadOnly(dataPath, drivers);
    if (raster.dataset) return raster;
    if (raster.envi)
        throwFileError(dataPath, gdal::lastError("GDAL's ENVI driver cannot open it with its header " +
                                                 raster.header.filename().string()));
    if (startsLikeTiff(dataPath)) throwFileError(dataPath, gdal::lastError("GDAL cannot read this GeoTIFF"));
    if (vrt && userVrtAllowed()) throwFileError(dataPath, gdal::lastError("GDAL cannot read this VRT"));
    if (vrt)
        throwFileError(
            dataPath,
            "is a GDAL virtual raster (VRT), which is not accepted: a VRT can make Spectramap read "
            "any other file or fetch one over the network; give the cube itself (" +
                std::string(kUserRasterFormats) +
                "), or --allow-vrt (SPECTRAMAP_ALLOW_VRT=1) to read "
                "a VRT of local files on purpose");
    throwFileError(dataPath,
                   std::string("not a raster format Spectramap reads (") + kUserRasterFormats + ")");
}

}  // namespace spectramap
