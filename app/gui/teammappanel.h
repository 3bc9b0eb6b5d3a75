#pragma once
// The Team Map dock: the flights of the open store (id, name, time range, frames, classifier, areas per
// class), each with a checkbox that shows it on the team map canvas, and toggles for the footprints, the
// latest layer and the changes layer (with the class transitions and their areas listed). Every toggle
// redraws from the data read once (TeamMapData); hovering the canvas names what is under the cursor.
#include <QWidget>

#include "teammapscene.h"

class QCheckBox;
class QLabel;
class QTableWidget;

namespace spectramap::gui {

class MapCanvas;

class TeamMapPanel : public QWidget {
    Q_OBJECT
  public:
    TeamMapPanel(MapCanvas* canvas, QWidget* parent = nullptr);

    // Shows a store's flights, every one checked (the layer toggles kept; the same store read again keeps
    // its unchecked flights and the view), and draws them.
    void setData(TeamMapData data);
    const TeamMapData& data() const { return data_; }
    const TeamMapSelection& selection() const { return selection_; }
    MapCanvas* canvas() const { return canvas_; }

    void setFlightShown(const QString& flightId, bool shown);  // as its checkbox does
    void setFootprintsShown(bool shown);
    void setLatestShown(bool shown);
    void setChangesShown(bool shown);

    QTableWidget* flightTable() const { return flights_; }
    QTableWidget* changeTable() const { return changeTable_; }
    QCheckBox* latestBox() const { return latest_; }
    QCheckBox* changesBox() const { return changes_; }
    QCheckBox* footprintsBox() const { return footprints_; }
    // What the canvas tooltip says at a map point (empty where nothing is drawn).
    QString describeAt(const QPointF& mapPoint) const;

  signals:
    void selectionChanged();

  private:
    void redraw();
    void fillFlights();
    void fillChanges();

    MapCanvas* canvas_;
    QLabel* storeLabel_;
    QTableWidget* flights_;
    QCheckBox* footprints_;
    QCheckBox* latest_;
    QCheckBox* changes_;
    QTableWidget* changeTable_;
    TeamMapData data_;
    TeamMapSelection selection_;
};

}  // namespace spectramap::gui
