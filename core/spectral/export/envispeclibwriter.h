#pragma once
// Writes a library as an ENVI spectral library: <stem>.sli (float32, little endian, one spectrum per line)
// and <stem>.hdr ("file type = ENVI Spectral Library", spectra names, wavelength in nm, fwhm when known), for
// ENVI, the EnMAP-Box, Spectral Python and GDAL. One row per reference spectrum: a class with several spectra
// gives rows "name", "name (2)", ..., which is how importLibrary names repeated records, so the file reads
// back.
//
// Bands: with options.wavelengthsNm empty, every spectrum must already have the same wavelengths (Error
// naming the first class that differs); with it given, every spectrum is resampled onto it (see resample.h),
// and bands out of a spectrum's range are written as NaN. The bands are written in the order given (the
// spectra's or the target's), never sorted: spectra on a cube whose spectrometers overlap (EnMAP: VNIR, then
// SWIR starting below the VNIR's end) keep the cube's band order in the file's one wavelength list, so each
// column is a band of that cube; importLibrary reads such a file back in wavelength order. Both files are
// staged and renamed into place together (StagedOutput), so a failed write leaves any previous library
// untouched.
#include <filesystem>
#include <vector>

#include "spectral/spectrallibrary.h"

namespace spectramap {

struct EnviLibraryExportOptions {
    std::vector<double>
        wavelengthsNm;           // resample onto these band centres (empty: keep the shared wavelengths)
    std::vector<double> fwhmNm;  // their FWHM (Gaussian resampling), written to the header; may be empty
};

// path: the data file, normally x.sli (the header is x.hdr beside it); it needs an extension.
void writeEnviSpectralLibrary(const SpectralLibrary& library, const std::filesystem::path& path,
                              const EnviLibraryExportOptions& options = {});

}  // namespace spectramap
