#pragma once
// The status bar's readouts, each of its own tab: the map position (MapView writes it) on the Map tab, the
// hovered pixel and the spectral plot's hovered wavelength on the Frame tab. Changing tabs clears them.
#include <QObject>
#include <QString>

class QLabel;
class QStatusBar;

namespace spectramap::gui {

class StatusReadouts : public QObject {
    Q_OBJECT
  public:
    explicit StatusReadouts(QStatusBar* bar);

    QLabel* mapPositionLabel() const { return mapPosition_; }
    QString mapPositionText() const;
    QString pixelText() const;
    void showPixel(int x, int y);    // x < 0: none
    void showWavelength(double nm);  // NaN: none
    void clear();

  private:
    QLabel* mapPosition_;
    QLabel* wavelength_;
    QLabel* pixel_;
};

}  // namespace spectramap::gui
