#pragma once
// What a field team notes down about the reference panels in a flight: which frame shows each, where
// (a rectangle in pixels) and its reflectance, as a constant or a spectrum file. `calibrate --panels` and the
// workstation's Calibration dialog read it; `demo-data --raw` writes it beside its flight.
//
//   {
//     "format": "spectramap-panels", "version": 1,
//     "panels": [
//       { "name": "white", "frame": 0, "x": 12, "y": 8, "width": 10, "height": 10, "reflectance": 0.95 },
//       { "name": "grey", "frame": 0, "x": 30, "y": 8, "width": 10, "height": 10,
//         "reflectanceFile": "grey_panel.csv" }          any library format; relative to this file
//     ]
//   }
//
// "frame" is the flight frame's id. Exactly one of "reflectance" (0 < r <= 1.5, a fraction) and
// "reflectanceFile".
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "calibrate/radiometriccalibration.h"

namespace spectramap {

inline constexpr const char* kPanelsFormatName = "spectramap-panels";
inline constexpr const char* kPanelsFileName = "panels.json";

struct PanelSpec {
    std::string name;
    int frameId = 0;
    PixelRect rect;
    std::optional<double> reflectance;     // a constant over the bands (fraction)
    std::filesystem::path reflectanceFile;  // or a spectrum, as written (relative to the panels file)
};

struct PanelsFile {
    std::vector<PanelSpec> panels;
    std::filesystem::path file;  // where it was read from: relative reflectance files resolve against it

    std::filesystem::path resolve(const std::filesystem::path& relative) const;
};

// Throws Error naming the file and the panel for every problem (no panels, a missing field, both or neither
// reflectance given, an empty rectangle, a name used twice).
PanelsFile loadPanelsFile(const std::filesystem::path& path);
PanelsFile panelsFromJson(const std::string& json, const std::filesystem::path& sourcePath);
std::string panelsToJson(const PanelsFile& panels);
void savePanelsFile(const PanelsFile& panels, const std::filesystem::path& path);  // atomically

// A panel's reflectance on the given bands: the constant, or its spectrum file (any library format, its
// first spectrum) resampled to the bands (FWHM optional). Throws Error naming the file and the bands (with
// their wavelengths) the spectrum does not cover.
std::vector<double> panelReflectanceOnBands(const PanelSpec& panel, const PanelsFile& file,
                                            const std::vector<double>& wavelengthsNm,
                                            const std::vector<double>& fwhmNm, int bands);

}  // namespace spectramap
