#include "classify/libraryreferences.h"

#include <cmath>

#include "cube/valueunit.h"
#include "spectral/resample.h"
#include "util/error.h"

namespace spectramap {

namespace {

bool sameBands(const ReferenceSpectrum& spectrum, const Cube& cube) {
    if (static_cast<int>(spectrum.values.size()) != cube.bands()) return false;
    if (spectrum.wavelengthsNm.empty() || !cube.hasWavelengths()) return true;
    for (int b = 0; b < cube.bands(); ++b)
        if (std::abs(spectrum.wavelengthsNm[b] - cube.metadata().wavelengthsNm[b]) > 1e-6) return false;
    return true;
}

std::vector<double> onCubeBands(const SpectralClass& cls, const ReferenceSpectrum& spectrum,
                                const Cube& cube) {
    if (sameBands(spectrum, cube)) return spectrum.values;
    const std::string who = "class \"" + cls.name + "\"";
    if (!cube.hasWavelengths() || spectrum.wavelengthsNm.empty())
        throw Error(who + " has " + std::to_string(spectrum.values.size()) + " values and the cube " +
                    std::to_string(cube.bands()) +
                    " bands, and without wavelengths on both sides they cannot be "
                    "matched");
    const ResampledSpectrum resampled =
        resampleSpectrum(spectrum, cube.metadata().wavelengthsNm, cube.metadata().fwhmNm);
    if (!resampled.outOfRangeBands.empty())
        throw Error(who + ": " + std::to_string(resampled.outOfRangeBands.size()) +
                    " of the cube's bands (from " +
                    std::to_string(cube.metadata().wavelengthsNm[resampled.outOfRangeBands.front()]) +
                    " nm) lie outside its spectrum's range; use a library that covers the cube");
    if (!resampled.noDataBands.empty())
        throw Error(who + ": its spectrum has no valid values near " +
                    std::to_string(resampled.noDataBands.size()) + " of the cube's bands");
    return resampled.values;
}

}  // namespace

std::vector<ClassReference> referencesForCube(const SpectralLibrary& library, const Cube& cube,
                                              ReferenceReport* report) {
    std::vector<ClassReference> references;
    // A cube storing reflectance x a scale factor (10000 in many products): reflectance references are put on
    // the same scale, so distances (Euclidean) compare like with like.
    const ValueUnit cubeUnit = valueUnitOf(cube.metadata(), cube.sampleType());
    const double reflectanceScale =
        cubeUnit.kind == ValueUnit::Kind::Reflectance ? cubeUnit.reflectanceScale : 1.0;
    for (const SpectralClass& cls : library.classes()) {
        if (cls.spectra.empty()) throw Error("class \"" + cls.name + "\" has no reference spectrum");
        ClassReference ref;
        ref.classId = cls.id;
        ref.name = cls.name;
        ref.spectrum.assign(cube.bands(), 0.0);
        for (const ReferenceSpectrum& spectrum : cls.spectra) {
            const std::vector<double> values = onCubeBands(cls, spectrum, cube);
            const double scale = spectrum.valueUnit == "reflectance" ? reflectanceScale : 1.0;
            for (int b = 0; b < cube.bands(); ++b)
                ref.spectrum[b] += values[b] * scale / cls.spectra.size();
        }
        // The kernels sum squares of references in 32-bit floats: a value beyond this would overflow them
        // and every score of the class would be NaN (nothing classified, no word why). Far above any
        // reflectance, radiance or digital number.
        constexpr double kLargestReferenceValue = 1e15;
        for (int b = 0; b < cube.bands(); ++b)
            if (std::isfinite(ref.spectrum[b]) && std::abs(ref.spectrum[b]) > kLargestReferenceValue)
                throw Error("class \"" + cls.name + "\": its reference value " + std::to_string(ref.spectrum[b]) +
                            " (cube band " + std::to_string(b + 1) + ") is too large to classify with (more than " +
                            "1e15 in magnitude); check the library's values and their scale");
        if (report && cls.spectra.front().valueUnit == "reflectance" &&
            cube.sampleType() != SampleType::Float32 && cubeUnit.kind != ValueUnit::Kind::Reflectance)
            report->warnings.push_back(
                "class \"" + cls.name +
                "\" is reflectance and the cube holds integers (DN?): angle-based measures "
                "(SAM, SCM, SID) are fine, Euclidean distances are not comparable");
        references.push_back(std::move(ref));
    }
    return references;
}

void applyClassThresholds(std::vector<ClassReference>& references, const std::map<int, double>& thresholds) {
    for (ClassReference& ref : references) {
        const auto own = thresholds.find(ref.classId);
        if (own != thresholds.end()) ref.threshold = own->second;
    }
}

}  // namespace spectramap
