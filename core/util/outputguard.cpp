#include "util/outputguard.h"

#include <sys/stat.h>

#include <algorithm>
#include <cctype>

#include "util/error.h"

namespace fs = std::filesystem;

namespace spectramap {

namespace {

std::string lowerExtension(const fs::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext;
}

fs::path withExtension(fs::path path, const char* ext) {
    return path.replace_extension(ext);
}

bool sameFile(const fs::path& a, const fs::path& b) {
    struct stat sa {
    }, sb{};
    if (::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0)
        return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
    // Not both there yet: the same name, once the links and the dots are resolved.
    std::error_code ea, eb;
    const fs::path ca = fs::weakly_canonical(fs::absolute(a), ea),
                   cb = fs::weakly_canonical(fs::absolute(b), eb);
    return !ea && !eb && ca == cb;
}

}  // namespace

void RunFiles::addInput(const fs::path& path, const std::string& role) {
    if (path.empty()) return;
    inputs_.push_back({path, role});
    const std::string ext = lowerExtension(path);
    if (ext == ".hdr") {
        // The data file GDAL pairs with the header.
        for (const char* data : {"", ".img", ".dat", ".raw", ".bsq", ".bil", ".bip", ".sli"})
            inputs_.push_back({withExtension(path, data), role});
    } else {
        inputs_.push_back({withExtension(path, ".hdr"), role});
        inputs_.push_back({fs::path(path.string() + ".hdr"), role});
        inputs_.push_back({fs::path(path.string() + ".aux.xml"), role});
    }
}

void RunFiles::addOutput(const fs::path& path, const std::string& role, bool raster) {
    if (path.empty()) return;
    outputs_.push_back({path, role});
    if (!raster) return;
    // GDAL keeps what a format has no place for in an .aux.xml; ENVI files come with a header.
    const std::string ext = lowerExtension(path);
    const bool envi = ext != ".tif" && ext != ".tiff" && ext != ".png" && ext != ".jpg" && ext != ".jpeg";
    outputs_.push_back({envi ? withExtension(path, ".hdr") : fs::path(path.string() + ".aux.xml"), role});
}

void RunFiles::addShapefileOutput(const fs::path& folder, const std::string& role) {
    for (const char* layer : {"features", "footprints"})
        for (const char* ext : {".shp", ".shx", ".dbf", ".prj", ".cpg"})
            outputs_.push_back({folder / (std::string(layer) + ext), role});
}

void RunFiles::refuseOverlaps() const {
    for (std::size_t i = 0; i < outputs_.size(); ++i) {
        const RunFile& out = outputs_[i];
        for (const RunFile& in : inputs_) {
            std::error_code ec;
            if (!fs::exists(in.path, ec)) continue;
            if (sameFile(out.path, in.path))
                throwFileError(out.path, "the output (" + out.role + ") is the input " + in.path.string() +
                                             " (" + in.role +
                                             "); refusing to overwrite it, choose another name");
        }
        for (std::size_t j = 0; j < i; ++j)
            if (outputs_[j].role != out.role && sameFile(out.path, outputs_[j].path))
                throwFileError(out.path, "given as two outputs (" + outputs_[j].role + " and " + out.role +
                                             "); each output needs its own name");
    }
}

}  // namespace spectramap
