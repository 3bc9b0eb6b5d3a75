#pragma once
// One entry point for every spectral library file Spectramap reads. The format is chosen by extension, then
// by content where extensions are ambiguous:
//   .json                      Spectramap library (loadLibraryJson; returned as saved, options ignored)
//   .sli / .hdr / x + x.hdr    ENVI spectral library
//   .txt                       USGS splib07 record ("splib07a Record=" title) or ECOSTRESS spectrum ("Name:"
//   header) .csv                       CSV library (name, wavelengths...)
// Every imported spectrum becomes one class named after its record (a repeated name gets " (2)", " (3)"...),
// coloured from paletteColour, with options.instanceLabel and Provenance::Kind::ImportedFile (file + record).
#include <filesystem>

#include "spectral/import/importcommon.h"
#include "spectral/spectrallibrary.h"

namespace spectramap {

enum class LibraryFileFormat { SpectramapJson, EnviSpectralLibrary, UsgsRecord, Ecostress, Csv };

// Error naming the file when it does not exist or is no format Spectramap reads.
LibraryFileFormat detectLibraryFormat(const std::filesystem::path& path);

// The imported records as a library named after the file; throws Error naming the file on any problem.
SpectralLibrary importLibrary(const std::filesystem::path& path, const ImportOptions& options = {});

// Adds imported records to a library as new classes (names made unique as above); returns how many were
// added.
int addImportedSpectra(SpectralLibrary& library, std::vector<ImportedSpectrum> spectra,
                       const std::string& instanceLabel = {});

// Adds copies of every class of `from` to `into`, each with the next free id and its name made unique as
// above; returns how many were added. Throws Error as SpectralLibrary::addClass does (`into` then holds the
// classes added before).
int mergeClasses(SpectralLibrary& into, const SpectralLibrary& from);

}  // namespace spectramap
