#pragma once
// The spectral reference library: the classes a user defines (by clicking pixels or importing records), each
// with one or more reference spectra. Spectra keep their own wavelengths; resampling to a cube happens on
// demand.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "util/colour.h"

namespace spectramap {

// Where a reference spectrum came from.
struct Provenance {
    enum class Kind { Manual, PickedPixel, ImportedFile, LabelMean };
    Kind kind = Kind::Manual;
    std::string file;    // the cube or library file
    std::string record;  // record name inside an imported library, or the label of a class mean
    int frame = -1;      // frame id for picked pixels (-1: a single cube)
    int x = -1, y = -1;  // picked pixel, image coordinates
    int pixelCount = 0;  // number of pixels averaged for LabelMean
    // How imported values were scaled into the stored ones (0.01 for percent, 1e-4 for x10000 integers).
    double scaleApplied = 1.0;
    std::string note;

    bool operator==(const Provenance&) const = default;
};
std::string provenanceKindName(Provenance::Kind kind);
std::optional<Provenance::Kind> provenanceKindFromName(const std::string& name);

struct ReferenceSpectrum {
    std::vector<double>
        wavelengthsNm;           // strictly increasing for imported spectra; cube band centres for picks
    std::vector<double> fwhmNm;  // optional, one per wavelength
    std::vector<double> values;  // one per wavelength, in valueUnit
    std::string valueUnit;       // "reflectance" (fraction), "DN", "radiance", ...
    Provenance provenance;

    bool operator==(const ReferenceSpectrum&) const = default;
};

struct SpectralClass {
    int id = 0;  // stable, > 0 (0 is "unknown" in label images)
    std::string name;
    Rgb8 colour;
    std::string instanceLabel;  // hierarchy path such as "landscape/vegetation/grass"
    std::vector<ReferenceSpectrum> spectra;

    bool operator==(const SpectralClass&) const = default;
};

class SpectralLibrary {
  public:
    std::string name;
    std::string description;

    const std::vector<SpectralClass>& classes() const { return classes_; }
    std::size_t size() const { return classes_.size(); }
    bool empty() const { return classes_.empty(); }

    // Adds a class; id 0 assigns the next free id. Throws Error on a duplicate name or id, or an empty name.
    SpectralClass& addClass(SpectralClass cls);
    // Adds a spectrum to the class of that name, creating the class (with a palette colour) if needed.
    SpectralClass& addSpectrum(const std::string& className, ReferenceSpectrum spectrum,
                               const std::string& instanceLabel = {});
    void removeClass(int id);
    SpectralClass* findById(int id);
    const SpectralClass* findById(int id) const;
    SpectralClass* findByName(const std::string& name);
    const SpectralClass* findByName(const std::string& name) const;
    int nextFreeId() const;

    bool operator==(const SpectralLibrary&) const = default;

  private:
    std::vector<SpectralClass> classes_;
};

}  // namespace spectramap
