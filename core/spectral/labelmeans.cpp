#include "spectral/labelmeans.h"

#include <cmath>
#include <map>

#include "spectral/bandmask.h"
#include "spectral/cubespectrum.h"
#include "util/error.h"

namespace spectramap {

SpectralLibrary libraryFromLabels(const Cube& cube, const LabelRaster& labels, const std::string& cubeFile,
                                  int ignoreLabel) {
    if (labels.width != cube.width() || labels.height != cube.height())
        throw Error("the label raster is " + std::to_string(labels.width) + " x " +
                    std::to_string(labels.height) + " pixels but the cube is " +
                    std::to_string(cube.width()) + " x " + std::to_string(cube.height()));
    struct Accumulator {
        std::vector<double> sum;
        int count = 0;
    };
    std::map<int, Accumulator> classes;
    // Over the bands the cube has data in: an EnMAP scene's empty water-vapour bands would make every
    // pixel invalid, and the class means hold only the kept bands.
    const BandMask mask = cubeDataBands(cube);
    for (int y = 0; y < cube.height(); ++y)
        for (int x = 0; x < cube.width(); ++x) {
            const int label = labels.at(x, y);
            if (label == 0 || label == ignoreLabel) continue;
            const std::vector<double> s = cube.spectrumAsDouble(x, y);
            bool anyNonZero = false;
            for (int b = 0; b < cube.bands(); ++b) anyNonZero = anyNonZero || (mask.kept(b) && s[b] != 0);
            if (!anyNonZero || !holdsDataInKeptBands(s, cube, mask)) continue;
            Accumulator& acc = classes[label];
            if (acc.sum.empty()) acc.sum.assign(cube.bands(), 0.0);
            for (int b = 0; b < cube.bands(); ++b) acc.sum[b] += s[b];
            ++acc.count;
        }
    if (classes.empty()) throw Error("no labelled pixel with a valid spectrum");
    SpectralLibrary library;
    library.name = "class means";
    int index = 0;
    for (const auto& [label, acc] : classes) {
        SpectralClass cls;
        cls.id = label;
        const LabelCategory* category = labels.category(label);
        cls.name = category && !category->name.empty() ? category->name : "class " + std::to_string(label);
        cls.colour = category ? category->colour : paletteColour(index);
        std::vector<double> mean(cube.bands());
        for (int b = 0; b < cube.bands(); ++b) mean[b] = acc.sum[b] / acc.count;
        ReferenceSpectrum spectrum = spectrumOfKeptBands(cube, mask, mean);
        spectrum.provenance.kind = Provenance::Kind::LabelMean;
        spectrum.provenance.file = cubeFile;
        spectrum.provenance.record = cls.name;
        spectrum.provenance.pixelCount = acc.count;
        cls.spectra.push_back(std::move(spectrum));
        library.addClass(std::move(cls));
        ++index;
    }
    return library;
}

}  // namespace spectramap
