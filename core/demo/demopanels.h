#pragma once
// The reference panels a field team lays out for a raw demo flight (`demo-data --raw`): a white panel
// (0.95, flat) and a grey one (about 0.30, with the slight slope of a real grey panel, given as a spectrum
// file), side by side near the first frame's lower-left corner, where no other frame of the plan looks. They
// lie on the ground, so every frame over them shows them; the truth raster leaves them unlabelled (0), so
// they count as no class.
#include <filesystem>
#include <vector>

#include "calibrate/panelsfile.h"
#include "demo/demoscene.h"

namespace spectramap {

struct DemoFlightOptions;
struct DemoFramePlan;

// Rows of the reflectance tables after the seven materials (demo_spectra::buildReflectanceTables).
inline constexpr int kDemoWhitePanel = 8;
inline constexpr int kDemoGreyPanel = 9;
inline constexpr int kDemoTableRows = 10;  // 0 unused, 1..7 materials, 8..9 panels

inline constexpr double kDemoWhitePanelReflectance = 0.95;
inline constexpr const char* kDemoGreyPanelFile = "grey_panel.csv";

struct DemoPanel {
    int table = 0;  // kDemoWhitePanel or kDemoGreyPanel
    const char* name = "";
    double westM = 0, eastM = 0, southM = 0, northM = 0;  // on the ground, local metres
    PixelRect rectPx;  // whole pixels of the first frame inside the panel, a pixel in from its edge
};

// The panels of this flight, placed from the plan's first frame.
std::vector<DemoPanel> demoPanels(const DemoFlightOptions& options, const DemoFramePlan& firstFrame);
// The table row of the panel at a ground point, 0 where there is none.
int demoPanelAt(const std::vector<DemoPanel>& panels, double eastM, double northM);

// A panel's reflectance (fraction) at a wavelength.
double demoPanelReflectance(int table, double wavelengthNm);

// The grey panel's spectrum as a CSV library (one row, 330-1050 nm every nm), what its maker supplies.
void writeDemoGreyPanelCsv(const std::filesystem::path& path);
// The panels file of the flight: each panel's first-frame rectangle, the white one's constant reflectance
// and the grey one's spectrum file.
PanelsFile demoPanelsFile(const std::vector<DemoPanel>& panels, int firstFrameId);

}  // namespace spectramap
