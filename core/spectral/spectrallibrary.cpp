#include "spectral/spectrallibrary.h"

#include <algorithm>
#include <array>
#include <cstdio>

#include "util/error.h"

namespace spectramap {

std::string provenanceKindName(Provenance::Kind kind) {
    switch (kind) {
        case Provenance::Kind::Manual:
            return "manual";
        case Provenance::Kind::PickedPixel:
            return "pixel";
        case Provenance::Kind::ImportedFile:
            return "import";
        case Provenance::Kind::LabelMean:
            return "label-mean";
    }
    return "manual";
}

std::optional<Provenance::Kind> provenanceKindFromName(const std::string& name) {
    for (auto kind : {Provenance::Kind::Manual, Provenance::Kind::PickedPixel, Provenance::Kind::ImportedFile,
                      Provenance::Kind::LabelMean})
        if (provenanceKindName(kind) == name) return kind;
    return std::nullopt;
}

int SpectralLibrary::nextFreeId() const {
    int maxId = 0;
    for (const auto& cls : classes_) maxId = std::max(maxId, cls.id);
    return maxId + 1;
}

SpectralClass& SpectralLibrary::addClass(SpectralClass cls) {
    if (cls.name.empty()) throw Error("a class needs a name");
    if (findByName(cls.name)) throw Error("the library already has a class named \"" + cls.name + "\"");
    if (cls.id < 0 || cls.id > 65535)
        throw Error("class id " + std::to_string(cls.id) + " is out of range 1-65535");
    if (cls.id == 0) cls.id = nextFreeId();
    if (findById(cls.id)) throw Error("the library already has a class with id " + std::to_string(cls.id));
    classes_.push_back(std::move(cls));
    return classes_.back();
}

SpectralClass& SpectralLibrary::addSpectrum(const std::string& className, ReferenceSpectrum spectrum,
                                            const std::string& instanceLabel) {
    SpectralClass* existing = findByName(className);
    if (!existing) {
        SpectralClass cls;
        cls.name = className;
        cls.colour = paletteColour(static_cast<int>(classes_.size()));
        cls.instanceLabel = instanceLabel;
        existing = &addClass(std::move(cls));
    }
    existing->spectra.push_back(std::move(spectrum));
    return *existing;
}

void SpectralLibrary::removeClass(int id) {
    std::erase_if(classes_, [id](const SpectralClass& cls) { return cls.id == id; });
}

SpectralClass* SpectralLibrary::findById(int id) {
    auto it = std::find_if(classes_.begin(), classes_.end(), [id](const auto& c) { return c.id == id; });
    return it == classes_.end() ? nullptr : &*it;
}
const SpectralClass* SpectralLibrary::findById(int id) const {
    return const_cast<SpectralLibrary*>(this)->findById(id);
}
SpectralClass* SpectralLibrary::findByName(const std::string& name) {
    auto it = std::find_if(classes_.begin(), classes_.end(), [&](const auto& c) { return c.name == name; });
    return it == classes_.end() ? nullptr : &*it;
}
const SpectralClass* SpectralLibrary::findByName(const std::string& name) const {
    return const_cast<SpectralLibrary*>(this)->findByName(name);
}

}  // namespace spectramap
