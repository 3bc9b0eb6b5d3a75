#include "cube/matcubereader.h"

#include <matio.h>

#include <cmath>
#include <limits>
#include <memory>

#include "util/error.h"
#include "util/inputfile.h"

namespace fs = std::filesystem;

namespace spectramap {

namespace {

struct MatCloser {
    void operator()(mat_t* m) const { Mat_Close(m); }
};
struct VarFreer {
    void operator()(matvar_t* v) const { Mat_VarFree(v); }
};
using MatPtr = std::unique_ptr<mat_t, MatCloser>;
using VarPtr = std::unique_ptr<matvar_t, VarFreer>;

bool isNumeric(const matvar_t* v) {
    switch (v->class_type) {
        case MAT_C_DOUBLE:
        case MAT_C_SINGLE:
        case MAT_C_INT8:
        case MAT_C_UINT8:
        case MAT_C_INT16:
        case MAT_C_UINT16:
        case MAT_C_INT32:
        case MAT_C_UINT32:
            return !v->isComplex && (v->rank == 2 || v->rank == 3);
        default:
            return false;
    }
}

const char* matClassName(matio_classes type) {
    switch (type) {
        case MAT_C_DOUBLE:
            return "double";
        case MAT_C_SINGLE:
            return "single";
        case MAT_C_INT8:
            return "int8";
        case MAT_C_UINT8:
            return "uint8";
        case MAT_C_INT16:
            return "int16";
        case MAT_C_UINT16:
            return "uint16";
        case MAT_C_INT32:
            return "int32";
        case MAT_C_UINT32:
            return "uint32";
        default:
            return "other";
    }
}

std::size_t elementCount(const matvar_t* v) {
    std::size_t n = 1;
    for (int i = 0; i < v->rank; ++i) n *= v->dims[i];
    return n;
}

MatPtr openMat(const fs::path& path) {
    requireRegularFile(path);
    MatPtr mat(Mat_Open(path.c_str(), MAT_ACC_RDONLY));
    if (!mat)
        throwFileError(path,
                       "not a MATLAB .mat file that libmatio can read (v7.3/HDF5 needs matio with HDF5)");
    return mat;
}

// The chosen variable's header (no data): by name, or the numeric array with the most elements.
std::string chooseVariable(mat_t* mat, const fs::path& path, const std::string& wanted) {
    std::string best;
    std::size_t bestCount = 0;
    std::string names;
    Mat_Rewind(mat);
    while (matvar_t* raw = Mat_VarReadNextInfo(mat)) {
        VarPtr info(raw);
        const std::string name = info->name ? info->name : "";
        names += (names.empty() ? "" : ", ") + name;
        if (!wanted.empty()) {
            if (name == wanted) {
                if (!isNumeric(info.get()))
                    throwFileError(path,
                                   "variable \"" + wanted + "\" is not a real 2-D or 3-D numeric array");
                return name;
            }
            continue;
        }
        if (isNumeric(info.get()) && elementCount(info.get()) > bestCount) {
            best = name;
            bestCount = elementCount(info.get());
        }
    }
    if (!wanted.empty()) throwFileError(path, "has no variable \"" + wanted + "\" (it has: " + names + ")");
    if (best.empty()) throwFileError(path, "holds no 2-D or 3-D numeric array (variables: " + names + ")");
    return best;
}

template <typename Source>
double valueAt(const void* data, std::size_t i) {
    return static_cast<double>(static_cast<const Source*>(data)[i]);
}

double (*accessorFor(matio_types type))(const void*, std::size_t) {
    switch (type) {
        case MAT_T_DOUBLE:
            return valueAt<double>;
        case MAT_T_SINGLE:
            return valueAt<float>;
        case MAT_T_INT8:
            return valueAt<std::int8_t>;
        case MAT_T_UINT8:
            return valueAt<std::uint8_t>;
        case MAT_T_INT16:
            return valueAt<std::int16_t>;
        case MAT_T_UINT16:
            return valueAt<std::uint16_t>;
        case MAT_T_INT32:
            return valueAt<std::int32_t>;
        case MAT_T_UINT32:
            return valueAt<std::uint32_t>;
        default:
            return nullptr;
    }
}

// The smallest cube type that holds every value exactly (MATLAB scenes are often integers stored as double).
SampleType losslessType(const matvar_t* v, double (*get)(const void*, std::size_t)) {
    switch (v->class_type) {
        case MAT_C_UINT8:
            return SampleType::UInt8;
        case MAT_C_UINT16:
            return SampleType::UInt16;
        case MAT_C_INT16:
            return SampleType::Int16;
        default:
            break;
    }
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    const std::size_t n = elementCount(v);
    for (std::size_t i = 0; i < n; ++i) {
        const double value = get(v->data, i);
        if (value != std::floor(value) || !std::isfinite(value)) return SampleType::Float32;
        lo = std::min(lo, value);
        hi = std::max(hi, value);
    }
    if (lo >= 0 && hi <= 255) return SampleType::UInt8;
    if (lo >= 0 && hi <= 65535) return SampleType::UInt16;
    if (lo >= -32768 && hi <= 32767) return SampleType::Int16;
    return SampleType::Float32;
}

CubeInfo describe(const matvar_t* v, const fs::path& path) {
    CubeInfo info;
    info.height = static_cast<int>(v->dims[0]);
    info.width = static_cast<int>(v->dims[1]);
    info.bands = v->rank == 3 ? static_cast<int>(v->dims[2]) : 1;
    if (info.bands == 0 || info.width == 0 || info.height == 0)
        throwFileError(path, std::string("variable \"") + v->name + "\" is empty");
    info.metadata.sourcePath = path.string();
    info.metadata.sourceFormat = "MATLAB";
    info.metadata.sourceInterleave = "BSQ (column-major)";
    info.metadata.sourceFields["variable"] = v->name;
    info.metadata.warnings.push_back(
        ".mat files carry no wavelengths; attach them from the scene's documentation");
    return info;
}

}  // namespace

CubeInfo readCubeInfoFromMat(const fs::path& path, const std::string& variable) {
    MatPtr mat = openMat(path);
    const std::string name = chooseVariable(mat.get(), path, variable);
    VarPtr info(Mat_VarReadInfo(mat.get(), name.c_str()));
    if (!info) throwFileError(path, "cannot read variable \"" + name + "\"");
    CubeInfo result = describe(info.get(), path);
    result.sampleType = SampleType::Float32;  // decided exactly only when the samples are read
    return result;
}

Cube readCubeFromMat(const fs::path& path, const std::string& variable) {
    MatPtr mat = openMat(path);
    const std::string name = chooseVariable(mat.get(), path, variable);
    VarPtr var(Mat_VarRead(mat.get(), name.c_str()));
    if (!var || !var->data)
        throwFileError(path, "cannot read the data of variable \"" + name + "\" (corrupt file?)");
    auto get = accessorFor(var->data_type);
    if (!get) throwFileError(path, "variable \"" + name + "\" has an unsupported element type");
    CubeInfo info = describe(var.get(), path);
    const SampleType type = losslessType(var.get(), get);
    info.metadata.sourceSampleType = matClassName(var->class_type);
    Cube cube(info.height, info.width, info.bands, type, false);
    const std::size_t rows = info.height, cols = info.width, bands = info.bands;
    // MATLAB is column-major: element (r, c, b) sits at r + c*rows + b*rows*cols.
    dispatchSampleType(type, [&](auto tag) {
        using T = decltype(tag);
        T* out = cube.samples<T>();
        for (std::size_t b = 0; b < bands; ++b)
            for (std::size_t c = 0; c < cols; ++c)
                for (std::size_t r = 0; r < rows; ++r)
                    out[(r * cols + c) * bands + b] =
                        static_cast<T>(get(var->data, r + c * rows + b * rows * cols));
    });
    cube.metadata() = std::move(info.metadata);
    return cube;
}

}  // namespace spectramap
