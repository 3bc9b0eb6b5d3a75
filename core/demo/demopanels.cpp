#include "demo/demopanels.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "demo/demoflight.h"
#include "util/error.h"

namespace fs = std::filesystem;

namespace spectramap {

namespace {

constexpr double kPanelSideM = 1.2;    // a common field panel; larger where pixels are coarse
constexpr double kMinPanelSidePx = 8;  // so a panel keeps a few whole pixels inside its edge
constexpr double kGreyCsvFirstNm = 330, kGreyCsvLastNm = 1050;

}  // namespace

std::vector<DemoPanel> demoPanels(const DemoFlightOptions& options, const DemoFramePlan& firstFrame) {
    const double gsdM = footprintSideM(firstFrame.heightAglM, firstFrame.fovDeg) / options.widthPx;
    // Both side by side inside the frame whatever its shape (raw frames are at least 32 px a side).
    const double sidePx = std::min(std::max(kPanelSideM / gsdM, kMinPanelSidePx),
                                   0.35 * std::min(options.widthPx, options.heightPx));
    const double bottomPx = 0.94 * options.heightPx, topPx = bottomPx - sidePx;
    std::vector<DemoPanel> panels;
    for (int i = 0; i < 2; ++i) {
        DemoPanel p;
        p.table = i == 0 ? kDemoWhitePanel : kDemoGreyPanel;
        p.name = i == 0 ? "white" : "grey";
        const double leftPx = 0.06 * options.widthPx + i * 1.5 * sidePx, rightPx = leftPx + sidePx;
        const LocalPointM a = demoImageToGround(options, firstFrame, leftPx, topPx);
        const LocalPointM b = demoImageToGround(options, firstFrame, rightPx, bottomPx);
        p.westM = std::min(a.eastM, b.eastM), p.eastM = std::max(a.eastM, b.eastM);
        p.southM = std::min(a.northM, b.northM), p.northM = std::max(a.northM, b.northM);
        // Whole pixels inside the panel, less one at each edge: where a field team would draw the rectangle.
        const int x0 = static_cast<int>(std::ceil(leftPx)) + 1,
                  x1 = static_cast<int>(std::floor(rightPx)) - 1;
        const int y0 = static_cast<int>(std::ceil(topPx)) + 1,
                  y1 = static_cast<int>(std::floor(bottomPx)) - 1;
        p.rectPx = {x0, y0, x1 - x0, y1 - y0};
        panels.push_back(p);
    }
    return panels;
}

int demoPanelAt(const std::vector<DemoPanel>& panels, double eastM, double northM) {
    for (const DemoPanel& p : panels)
        if (eastM >= p.westM && eastM < p.eastM && northM >= p.southM && northM < p.northM) return p.table;
    return 0;
}

double demoPanelReflectance(int table, double wavelengthNm) {
    if (table == kDemoWhitePanel) return kDemoWhitePanelReflectance;
    // A grey panel's paint: a little darker in the UV-blue, a gentle rise into the NIR.
    const double x = (wavelengthNm - 650.0) / 350.0;
    return 0.30 + 0.012 * x - 0.02 * std::exp(-std::pow((wavelengthNm - 340.0) / 45.0, 2));
}

void writeDemoGreyPanelCsv(const fs::path& path) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) throwFileError(path, "cannot create the file");
    out << "# Grey reference panel of the Spectramap demo flight: reflectance (fraction), wavelengths in "
           "nm\n";
    out << "name";
    for (double nm = kGreyCsvFirstNm; nm <= kGreyCsvLastNm; nm += 1) out << ',' << static_cast<int>(nm);
    out << "\ngrey panel";
    char value[32];
    for (double nm = kGreyCsvFirstNm; nm <= kGreyCsvLastNm; nm += 1) {
        std::snprintf(value, sizeof value, ",%.5f", demoPanelReflectance(kDemoGreyPanel, nm));
        out << value;
    }
    out << '\n';
    if (!out.flush()) throwFileError(path, "cannot write the file");
}

PanelsFile demoPanelsFile(const std::vector<DemoPanel>& panels, int firstFrameId) {
    PanelsFile file;
    for (const DemoPanel& p : panels) {
        PanelSpec spec;
        spec.name = p.name;
        spec.frameId = firstFrameId;
        spec.rect = p.rectPx;
        if (p.table == kDemoWhitePanel)
            spec.reflectance = kDemoWhitePanelReflectance;
        else
            spec.reflectanceFile = kDemoGreyPanelFile;
        file.panels.push_back(spec);
    }
    return file;
}

}  // namespace spectramap
