#pragma once
// The reference panels a field team lays out for a raw demo flight (`demo-data --raw`): sets of a white panel
// (0.95, flat) and a grey one (about 0.30, with the slight slope of a real grey panel, given as a spectrum
// file) side by side. The first set lies where the first frame and as many others as possible see it; more
// sets are laid where a frame would otherwise show none, so every frame sees panels, and the calibration can
// measure the light of each (a passing cloud) against the first frame's (source/flightcalibration.h). They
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
    int table = 0;   // kDemoWhitePanel or kDemoGreyPanel
    char set = 'A';  // the set it belongs to, in the order they were laid
    double westM = 0, eastM = 0, southM = 0, northM = 0;  // on the ground, local metres
    std::string name() const;                             // "white A"
};

// Where a frame shows a panel whole: the pixels inside it, a pixel in from its edge.
struct DemoPanelView {
    int panel = 0;  // index into the panels
    int frameId = 0;
    PixelRect rectPx;
};

// The panels of this flight (its whole plan).
std::vector<DemoPanel> demoPanels(const DemoFlightOptions& options, const std::vector<DemoFramePlan>& plan);
// Every frame's whole views of the panels, in frame order.
std::vector<DemoPanelView> demoPanelViews(const DemoFlightOptions& options,
                                          const std::vector<DemoFramePlan>& plan,
                                          const std::vector<DemoPanel>& panels);
// The table row of the panel at a ground point, 0 where there is none.
int demoPanelAt(const std::vector<DemoPanel>& panels, double eastM, double northM);

// A panel's reflectance (fraction) at a wavelength.
double demoPanelReflectance(int table, double wavelengthNm);

// The grey panel's spectrum as a CSV library (one row, 330-1050 nm every nm), what its maker supplies.
void writeDemoGreyPanelCsv(const std::filesystem::path& path);
// The panels file of the flight: one entry per view ("white A, frame 3"), the white panels' constant
// reflectance and the grey ones' spectrum file. The first frame's views come first: they are the reference.
PanelsFile demoPanelsFile(const std::vector<DemoPanel>& panels, const std::vector<DemoPanelView>& views);

}  // namespace spectramap
