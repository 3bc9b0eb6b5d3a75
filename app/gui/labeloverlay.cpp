#include "labeloverlay.h"

#include <cstring>

namespace spectramap::gui {

std::map<int, QColor> LabelOverlay::classColours(const SpectralLibrary& library) {
    std::map<int, QColor> colours;
    for (const SpectralClass& cls : library.classes()) colours[cls.id] = toQColor(cls.colour);
    return colours;
}

QImage LabelOverlay::labelImage(const std::vector<std::uint16_t>& labels, int width, int height,
                                const std::map<int, QColor>& colours) {
    if (width <= 0 || height <= 0 || labels.size() != static_cast<std::size_t>(width) * height) return {};
    QImage image(width, height, QImage::Format_RGB32);
    for (int y = 0; y < height; ++y) {
        auto* line = reinterpret_cast<QRgb*>(image.scanLine(y));
        for (int x = 0; x < width; ++x) {
            const auto it = colours.find(labels[static_cast<std::size_t>(y) * width + x]);
            line[x] = it == colours.end() ? qRgb(0, 0, 0) : it->second.rgb();
        }
    }
    return image;
}

QImage LabelOverlay::edgeImage(const std::vector<std::uint8_t>& edges, int width, int height) {
    if (width <= 0 || height <= 0 || edges.size() != static_cast<std::size_t>(width) * height) return {};
    QImage image(width, height, QImage::Format_ARGB32);
    for (int y = 0; y < height; ++y) {
        auto* line = reinterpret_cast<QRgb*>(image.scanLine(y));
        for (int x = 0; x < width; ++x)
            line[x] = edges[static_cast<std::size_t>(y) * width + x] ? qRgba(255, 255, 255, 255)
                                                                     : qRgba(0, 0, 0, 0);
    }
    return image;
}

QPainterPath LabelOverlay::polygonPath(const std::vector<GridPolygon>& polygons) {
    QPainterPath path;
    for (const GridPolygon& polygon : polygons) {
        for (const Ring& ring : polygon.rings) {
            if (ring.size() < 3) continue;
            path.moveTo(ring[0].x, ring[0].y);
            for (std::size_t i = 1; i < ring.size(); ++i) path.lineTo(ring[i].x, ring[i].y);
            path.closeSubpath();
        }
    }
    return path;
}

QImage LabelOverlay::rgbImage(const RgbImage& rgb) {
    QImage image(rgb.width, rgb.height, QImage::Format_RGB888);
    for (int y = 0; y < rgb.height; ++y)
        std::memcpy(image.scanLine(y), rgb.rgb.data() + static_cast<std::size_t>(y) * rgb.width * 3,
                    static_cast<std::size_t>(rgb.width) * 3);
    return image;
}

}  // namespace spectramap::gui
