#pragma once
// Turns a label image into pictures for the image view: class colours (unknown in black) and the edge image.
#include <QColor>
#include <QImage>
#include <QPainterPath>

#include <cstdint>
#include <map>
#include <vector>

#include "cube/falsergb.h"
#include "segment/gridgeometry.h"
#include "spectral/spectrallibrary.h"

namespace spectramap::gui {

inline QColor toQColor(Rgb8 c) {
    return QColor(c.r, c.g, c.b);
}
inline Rgb8 toRgb8(const QColor& c) {
    return Rgb8{static_cast<std::uint8_t>(c.red()), static_cast<std::uint8_t>(c.green()),
                static_cast<std::uint8_t>(c.blue())};
}

class LabelOverlay {
  public:
    // Colours of the library's classes by id; labels without a class are drawn like unknown.
    static std::map<int, QColor> classColours(const SpectralLibrary& library);
    // A false-RGB rendering as a QImage (copied row by row: QImage rows are 32-bit aligned).
    static QImage rgbImage(const RgbImage& rgb);
    // Opaque RGB image, one pixel per label; the view blends it with its opacity.
    static QImage labelImage(const std::vector<std::uint16_t>& labels, int width, int height,
                             const std::map<int, QColor>& colours);
    // Edges (255) as opaque white, everything else transparent.
    static QImage edgeImage(const std::vector<std::uint8_t>& edges, int width, int height);
    // Every ring of the polygons as one path, in pixel-corner coordinates (the image view's scene units).
    static QPainterPath polygonPath(const std::vector<GridPolygon>& polygons);
};

}  // namespace spectramap::gui
