#include "demo/demopanels.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <optional>
#include <string>

#include "demo/demoflight.h"
#include "util/error.h"

namespace fs = std::filesystem;

namespace spectramap {

namespace {

constexpr double kPanelSideM = 1.2;    // a common field panel; larger where pixels are coarse
constexpr double kMinPanelSidePx = 8;  // so a panel keeps a few whole pixels inside its edge
constexpr double kGreyCsvFirstNm = 330, kGreyCsvLastNm = 1050;

struct Axes {
    double gsdM = 0, rightE = 1, rightN = 0, forwardE = 0, forwardN = 1;
};

Axes axesOf(const DemoFlightOptions& options, const DemoFramePlan& frame) {
    Axes a;
    a.gsdM = footprintSideM(frame.heightAglM, frame.fovDeg) / options.widthPx;
    const double heading = frame.headingDeg * std::numbers::pi / 180.0;
    a.forwardE = std::sin(heading), a.forwardN = std::cos(heading);
    a.rightE = std::cos(heading), a.rightN = -std::sin(heading);
    return a;
}

// The whole pixels of a frame inside a ground rectangle, a pixel in from its edge; nullopt unless the frame
// shows it whole with at least 3 x 3 of them.
std::optional<PixelRect> viewOf(const DemoFlightOptions& options, const DemoFramePlan& frame,
                                const DemoPanel& p) {
    const Axes a = axesOf(options, frame);
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const double e : {p.westM, p.eastM})
        for (const double n : {p.southM, p.northM}) {
            const double de = e - frame.eastM, dn = n - frame.northM;
            const double u = de * a.rightE + dn * a.rightN, v = de * a.forwardE + dn * a.forwardN;
            const double x = u / a.gsdM + options.widthPx / 2.0, y = options.heightPx / 2.0 - v / a.gsdM;
            x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
        }
    if (x0 < -1 || y0 < -1 || x1 > options.widthPx + 1 || y1 > options.heightPx + 1) return std::nullopt;
    const int left = static_cast<int>(std::ceil(x0)) + 1, right = static_cast<int>(std::floor(x1)) - 1;
    const int top = static_cast<int>(std::ceil(y0)) + 1, bottom = static_cast<int>(std::floor(y1)) - 1;
    if (left < 0 || top < 0 || right > options.widthPx || bottom > options.heightPx) return std::nullopt;
    if (right - left < 3 || bottom - top < 3) return std::nullopt;
    return PixelRect{left, top, right - left, bottom - top};
}

// A white and a grey panel side by side, centred on image position (cx, cy) of a frame.
std::array<DemoPanel, 2> setAt(const DemoFlightOptions& options, const DemoFramePlan& frame, double cx,
                               double cy, double sidePx, char set) {
    std::array<DemoPanel, 2> pair;
    for (int i = 0; i < 2; ++i) {
        DemoPanel& p = pair[i];
        p.table = i == 0 ? kDemoWhitePanel : kDemoGreyPanel;
        p.set = set;
        const double left = cx - 1.25 * sidePx + i * 1.5 * sidePx, top = cy - sidePx / 2;
        const LocalPointM a = demoImageToGround(options, frame, left, top);
        const LocalPointM b = demoImageToGround(options, frame, left + sidePx, top + sidePx);
        p.westM = std::min(a.eastM, b.eastM), p.eastM = std::max(a.eastM, b.eastM);
        p.southM = std::min(a.northM, b.northM), p.northM = std::max(a.northM, b.northM);
    }
    return pair;
}

bool overlaps(const DemoPanel& a, const DemoPanel& b, double marginM) {
    return a.westM < b.eastM + marginM && b.westM < a.eastM + marginM && a.southM < b.northM + marginM &&
           b.southM < a.northM + marginM;
}

}  // namespace

std::string DemoPanel::name() const {
    return std::string(table == kDemoWhitePanel ? "white " : "grey ") + set;
}

std::vector<DemoPanel> demoPanels(const DemoFlightOptions& options, const std::vector<DemoFramePlan>& plan) {
    std::vector<DemoPanel> panels;
    if (plan.empty()) return panels;
    const double gsdM = footprintSideM(plan[0].heightAglM, plan[0].fovDeg) / options.widthPx;
    const double sidePx = std::min(std::max(kPanelSideM / gsdM, kMinPanelSidePx),
                                   0.25 * std::min(options.widthPx, options.heightPx));
    const double halfW = 1.25 * sidePx + 2, halfH = sidePx / 2 + 2;
    // Frames near a point: those whose footprint centre is within one footprint diagonal (the plan is a
    // grid).
    const double reachM = 1.5 * footprintSideM(plan[0].heightAglM, plan[0].fovDeg) *
                          std::max(1.0, static_cast<double>(options.heightPx) / options.widthPx);
    auto framesSeeing = [&](const std::array<DemoPanel, 2>& set) {
        const double e = set[0].westM, n = set[0].southM;
        int count = 0;
        for (const DemoFramePlan& f : plan)
            if (std::abs(f.eastM - e) < reachM && std::abs(f.northM - n) < reachM &&
                viewOf(options, f, set[0]) && viewOf(options, f, set[1]))
                ++count;
        return count;
    };
    // Top right first: on a lawn-mower plan that corner of the first frame is seen by the next frame along
    // the line and by the neighbouring line too.
    static constexpr double kCandidates[][2] = {{0.85, 0.15}, {0.15, 0.15}, {0.85, 0.85},
                                                {0.15, 0.85}, {0.5, 0.15},  {0.5, 0.85},
                                                {0.85, 0.5},  {0.15, 0.5},  {0.5, 0.5}};
    char set = 'A';
    for (const DemoFramePlan& frame : plan) {
        bool seen = false;
        for (std::size_t i = 0; i + 1 < panels.size() && !seen; i += 2)
            seen = viewOf(options, frame, panels[i]) && viewOf(options, frame, panels[i + 1]);
        if (seen || set > 'Z') continue;
        int bestCount = 0;
        std::array<DemoPanel, 2> best;
        for (const auto& c : kCandidates) {
            const double cx = std::clamp(c[0] * options.widthPx, halfW, options.widthPx - halfW);
            const double cy = std::clamp(c[1] * options.heightPx, halfH, options.heightPx - halfH);
            const std::array<DemoPanel, 2> candidate = setAt(options, frame, cx, cy, sidePx, set);
            bool clear = true;
            for (const DemoPanel& p : panels)
                clear = clear && !overlaps(p, candidate[0], sidePx * gsdM) &&
                        !overlaps(p, candidate[1], sidePx * gsdM);
            if (!clear || !viewOf(options, frame, candidate[0]) || !viewOf(options, frame, candidate[1]))
                continue;
            const int count = framesSeeing(candidate);
            if (count > bestCount) bestCount = count, best = candidate;
        }
        if (bestCount == 0) continue;
        panels.push_back(best[0]);
        panels.push_back(best[1]);
        ++set;
    }
    return panels;
}

std::vector<DemoPanelView> demoPanelViews(const DemoFlightOptions& options,
                                          const std::vector<DemoFramePlan>& plan,
                                          const std::vector<DemoPanel>& panels) {
    std::vector<DemoPanelView> views;
    for (const DemoFramePlan& frame : plan)
        for (std::size_t i = 0; i < panels.size(); ++i)
            if (const auto rect = viewOf(options, frame, panels[i]))
                views.push_back({static_cast<int>(i), frame.id, *rect});
    return views;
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

PanelsFile demoPanelsFile(const std::vector<DemoPanel>& panels, const std::vector<DemoPanelView>& views) {
    PanelsFile file;
    for (const DemoPanelView& view : views) {
        const DemoPanel& p = panels.at(view.panel);
        PanelSpec spec;
        spec.name = p.name() + ", frame " + std::to_string(view.frameId);
        spec.frameId = view.frameId;
        spec.rect = view.rectPx;
        if (p.table == kDemoWhitePanel)
            spec.reflectance = kDemoWhitePanelReflectance;
        else
            spec.reflectanceFile = kDemoGreyPanelFile;
        file.panels.push_back(spec);
    }
    return file;
}

}  // namespace spectramap
