#pragma once
// What every spectral-library importer shares: the options a user can give, the record an importer returns,
// and the unit and scale rules, so that all formats end up as nanometres and reflectance fractions the same
// way.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "spectral/spectrallibrary.h"
#include "util/text.h"

namespace spectramap {

enum class WavelengthUnit { Guess, Nanometres, Micrometres };

struct ImportOptions {
    std::string instanceLabel;  // given to every imported class (empty: none)
    // Multiplies the stored values by this instead of detecting the scale (1: keep the values as they are).
    std::optional<double> valueScale;
    // For files that do not say (CSV, ENVI without "wavelength units"): Guess means all < 30 is micrometres.
    WavelengthUnit wavelengthUnit = WavelengthUnit::Guess;
    // USGS splib07 records: explicit wavelength / bandpass files (default: found from the spectrometer code
    // in the record's file name, in its folder and up to three folders above).
    std::filesystem::path usgsWavelengthFile;
    std::filesystem::path usgsFwhmFile;
};

// One spectrum read from a file: wavelengths in nm and strictly increasing, values scaled as recorded in
// spectrum.provenance.scaleApplied, provenance kind ImportedFile with file and record filled in.
struct ImportedSpectrum {
    std::string name;
    ReferenceSpectrum spectrum;
};

// Factor from a unit name ("Nanometers", "micrometers", "um", "µm", "microns", "nm") to nm; nullopt when the
// text names no length unit ("Unknown", empty). Wavenumbers are rejected by the callers.
std::optional<double> nanometresPerUnit(const std::string& unitText);
// The factor to nm for a list of wavelengths in an unknown unit: all below 30 means micrometres (no imaging
// spectrometer measures below 30 nm, and none beyond 30 µm in a reflectance library), else nanometres.
double guessNanometresPerUnit(const std::vector<double>& wavelengths);
double nanometresPerUnit(WavelengthUnit unit, const std::vector<double>& wavelengths);
// value * factor, rounded to 1e-9 nm so that 0.46 µm becomes 460 nm and not 460.00000000000006.
double toNanometres(double value, double factor);
void toNanometres(std::vector<double>& values, double factor);

// Scale that turns reflectance stored as x10000 integers, percent or fractions into a fraction, from the
// largest absolute finite value of a whole file (one spectrum alone can be dark): > 200 means x10000 (1e-4),
// > 2.5 means percent (0.01), else a fraction already (1).
double guessReflectanceScale(double maxAbsValue);
double maxAbsFinite(const std::vector<double>& values);

// Sorts a spectrum by increasing wavelength (some files run from long to short wavelengths) and merges
// samples that share a wavelength by averaging their valid values (instruments with overlapping detectors
// repeat them). fwhmNm may be empty; otherwise it is kept parallel to the wavelengths.
void sortByWavelength(std::vector<double>& wavelengthsNm, std::vector<double>& fwhmNm,
                      std::vector<double>& values);

// An imported record in the library's form: values multiplied by `scale` (to reflectance), samples sorted by
// wavelength, provenance kind ImportedFile with file, record = name and scaleApplied.
ImportedSpectrum makeImportedSpectrum(std::string name, std::vector<double> wavelengthsNm,
                                      std::vector<double> fwhmNm, std::vector<double> values, double scale,
                                      const std::string& file, const std::string& valueUnit = "reflectance");

}  // namespace spectramap
