#include "teammappanel.h"

#include <QCheckBox>
#include <QDateTime>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QTimeZone>
#include <QVBoxLayout>

#include "mapcanvas.h"

namespace spectramap::gui {

namespace {

enum FlightColumn { kShown, kId, kName, kTime, kFrames, kClassifier, kAreas, kFlightColumns };

QString utcText(qint64 ms) {
    return QDateTime::fromMSecsSinceEpoch(ms, QTimeZone::utc()).toString("yyyy-MM-dd HH:mm");
}

QTableWidgetItem* readOnly(const QString& text) {
    auto* item = new QTableWidgetItem(text);
    item->setFlags(item->flags() & ~Qt::ItemIsEditable);
    return item;
}

}  // namespace

TeamMapPanel::TeamMapPanel(MapCanvas* canvas, QWidget* parent) : QWidget(parent), canvas_(canvas) {
    setObjectName("TeamMapPanel");
    // The flights and the toggles on the left, the changes on the right.
    auto* columns = new QHBoxLayout(this);
    auto* layout = new QVBoxLayout;
    columns->addLayout(layout, 3);
    storeLabel_ = new QLabel(tr("No team map open (Map > Open Team Map...)"), this);
    storeLabel_->setWordWrap(true);
    layout->addWidget(storeLabel_);
    flights_ = new QTableWidget(0, kFlightColumns, this);
    flights_->setObjectName("teamMapFlights");
    flights_->setHorizontalHeaderLabels({tr("Show"), tr("Flight"), tr("Name"), tr("Time (UTC)"), tr("Frames"),
                                         tr("Classifier"), tr("Area per class (m²)")});
    flights_->verticalHeader()->hide();
    flights_->horizontalHeader()->setStretchLastSection(true);
    flights_->setSelectionBehavior(QAbstractItemView::SelectRows);
    layout->addWidget(flights_, 1);
    footprints_ = new QCheckBox(tr("Foot&prints"), this);
    footprints_->setChecked(selection_.footprints);
    latest_ = new QCheckBox(tr("Late&st (the newest flight at each point)"), this);
    changes_ = new QCheckBox(tr("&Changes (class transitions between flights)"), this);
    auto* toggles = new QHBoxLayout;
    for (QCheckBox* box : {footprints_, latest_, changes_}) toggles->addWidget(box);
    toggles->addStretch();
    layout->addLayout(toggles);
    changeTable_ = new QTableWidget(0, 3, this);
    changeTable_->setObjectName("teamMapChanges");
    changeTable_->setHorizontalHeaderLabels({tr("Flights"), tr("Change"), tr("Area (m²)")});
    changeTable_->verticalHeader()->hide();
    changeTable_->horizontalHeader()->setStretchLastSection(true);
    columns->addWidget(changeTable_, 2);
    connect(footprints_, &QCheckBox::toggled, this, &TeamMapPanel::setFootprintsShown);
    connect(latest_, &QCheckBox::toggled, this, &TeamMapPanel::setLatestShown);
    connect(changes_, &QCheckBox::toggled, this, &TeamMapPanel::setChangesShown);
    connect(flights_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
        if (item->column() != kShown) return;
        const QString id = item->data(Qt::UserRole).toString();
        const bool shown = item->checkState() == Qt::Checked;
        if (shown == (selection_.flights.count(id) > 0)) return;
        if (shown)
            selection_.flights.insert(id);
        else
            selection_.flights.erase(id);
        redraw();
    });
    canvas_->setPlaceholderText(tr("Open a team map (Map > Open Team Map...) and check its flights"));
    connect(canvas_, &MapCanvas::mapPointHovered, this, [this](QPointF mapPoint, bool inside) {
        canvas_->setToolTip(inside ? describeAt(mapPoint) : QString());
    });
}

void TeamMapPanel::setData(TeamMapData data) {
    // The same store read again (after a publish): the flights unchecked stay so, the view stays put.
    const bool sameStore = data.store == data_.store;
    std::set<QString> hidden;
    if (sameStore)
        for (const TeamMapFlight& f : data_.flights)
            if (!selection_.flights.count(f.flightId)) hidden.insert(f.flightId);
    data_ = std::move(data);
    selection_.flights.clear();
    for (const TeamMapFlight& f : data_.flights)
        if (!hidden.count(f.flightId)) selection_.flights.insert(f.flightId);
    storeLabel_->setText(
        tr("%1: %n flight(s)", nullptr, static_cast<int>(data_.flights.size())).arg(data_.store));
    fillFlights();
    fillChanges();
    if (!sameStore) canvas_->clear();  // a new store: zoom to it
    redraw();
}

void TeamMapPanel::fillFlights() {
    const QSignalBlocker blocker(flights_);
    flights_->setRowCount(static_cast<int>(data_.flights.size()));
    for (int row = 0; row < static_cast<int>(data_.flights.size()); ++row) {
        const TeamMapFlight& f = data_.flights[row];
        auto* shown = new QTableWidgetItem();
        shown->setFlags(Qt::ItemIsUserCheckable | Qt::ItemIsEnabled | Qt::ItemIsSelectable);
        shown->setCheckState(selection_.flights.count(f.flightId) ? Qt::Checked : Qt::Unchecked);
        shown->setData(Qt::UserRole, f.flightId);
        flights_->setItem(row, kShown, shown);
        flights_->setItem(row, kId, readOnly(f.flightId));
        flights_->setItem(row, kName, readOnly(f.name));
        flights_->setItem(row, kTime,
                          readOnly(tr("%1 – %2").arg(utcText(f.startUtcMs), utcText(f.endUtcMs))));
        flights_->setItem(row, kFrames, readOnly(QString::number(f.frameCount)));
        flights_->setItem(row, kClassifier, readOnly(f.classifier));
        QStringList areas;
        for (const auto& area : f.classAreasM2)
            areas << tr("%1 %2").arg(area.first).arg(area.second, 0, 'f', 1);
        flights_->setItem(row, kAreas, readOnly(areas.join(", ")));
    }
    flights_->resizeColumnsToContents();
}

void TeamMapPanel::fillChanges() {
    changeTable_->setRowCount(static_cast<int>(data_.changeRows.size()));
    for (int row = 0; row < static_cast<int>(data_.changeRows.size()); ++row) {
        const TeamMapChange& c = data_.changeRows[row];
        changeTable_->setItem(row, 0, readOnly(changeText(c.fromFlight, c.toFlight)));
        changeTable_->setItem(row, 1, readOnly(changeText(c.fromClass, c.toClass)));
        changeTable_->setItem(row, 2, readOnly(QString::number(c.areaM2, 'f', 1)));
    }
    changeTable_->resizeColumnsToContents();
}

void TeamMapPanel::setFlightShown(const QString& flightId, bool shown) {
    for (int row = 0; row < flights_->rowCount(); ++row)
        if (QTableWidgetItem* item = flights_->item(row, kShown);
            item->data(Qt::UserRole).toString() == flightId)
            item->setCheckState(shown ? Qt::Checked : Qt::Unchecked);  // itemChanged redraws
}

void TeamMapPanel::setFootprintsShown(bool shown) {
    if (selection_.footprints == shown) return;
    selection_.footprints = shown;
    footprints_->setChecked(shown);
    redraw();
}

void TeamMapPanel::setLatestShown(bool shown) {
    if (selection_.latest == shown) return;
    selection_.latest = shown;
    latest_->setChecked(shown);
    redraw();
}

void TeamMapPanel::setChangesShown(bool shown) {
    if (selection_.changes == shown) return;
    selection_.changes = shown;
    changes_->setChecked(shown);
    redraw();
}

void TeamMapPanel::redraw() {
    canvas_->setScene(compose(data_, selection_));
    emit selectionChanged();
}

QString TeamMapPanel::describeAt(const QPointF& mapPoint) const {
    const MapSceneFeature* f = canvas_->scene().featureAt(mapPoint);
    if (!f) return {};
    if (f->fill != Qt::SolidPattern)
        return tr("Change %1 (flights %2): %3 m²")
            .arg(f->className, f->instanceLabel)
            .arg(f->areaM2, 0, 'f', 1);
    return tr("%1, flight %2: %3 m²").arg(f->className, f->instanceLabel).arg(f->areaM2, 0, 'f', 1);
}

}  // namespace spectramap::gui
