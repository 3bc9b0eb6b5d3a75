#include "paneltable.h"

#include <QHeaderView>

#include "util/error.h"

namespace spectramap::gui {

namespace {
QTableWidgetItem* cellOf(const QString& text) {
    return new QTableWidgetItem(text);
}
}  // namespace

PanelTable::PanelTable(QWidget* parent) : QTableWidget(0, ColumnCount, parent) {
    setObjectName("panelTable");
    setHorizontalHeaderLabels({tr("Name"), tr("Frame"), tr("X"), tr("Y"), tr("Width"), tr("Height"),
                               tr("Reflectance"), tr("Spectrum file")});
    horizontalHeaderItem(Reflectance)
        ->setToolTip(tr("The panel's reflectance as a fraction (0.99), or leave "
                        "it empty and give a spectrum file"));
    horizontalHeaderItem(SpectrumFile)
        ->setToolTip(
            tr("The panel's reflectance spectrum (CSV or any library format), resampled to the bands"));
    horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    horizontalHeader()->setSectionResizeMode(SpectrumFile, QHeaderView::Stretch);
    verticalHeader()->setVisible(false);
    setSelectionBehavior(QAbstractItemView::SelectRows);
    connect(this, &QTableWidget::itemChanged, this, &PanelTable::panelsChanged);
}

void PanelTable::addPanel(const PanelSpec& panel) {
    QSignalBlocker blocker(this);
    const int row = rowCount();
    insertRow(row);
    setItem(row, Name, cellOf(QString::fromStdString(panel.name)));
    setItem(row, Frame, cellOf(QString::number(panel.frameId)));
    setItem(row, X, cellOf(QString::number(panel.rect.x)));
    setItem(row, Y, cellOf(QString::number(panel.rect.y)));
    setItem(row, Width, cellOf(QString::number(panel.rect.width)));
    setItem(row, Height, cellOf(QString::number(panel.rect.height)));
    setItem(row, Reflectance, cellOf(panel.reflectance ? QString::number(*panel.reflectance) : QString()));
    setItem(row, SpectrumFile, cellOf(QString::fromStdString(panel.reflectanceFile.string())));
    blocker.unblock();
    emit panelsChanged();
}

void PanelTable::setPanels(const PanelsFile& file) {
    {
        const QSignalBlocker blocker(this);
        setRowCount(0);
    }
    for (PanelSpec panel : file.panels) {
        if (!panel.reflectanceFile.empty()) panel.reflectanceFile = file.resolve(panel.reflectanceFile);
        addPanel(panel);
    }
    emit panelsChanged();
}

PanelSpec PanelTable::rowPanel(int row) const {
    const auto text = [this, row](int column) {
        const QTableWidgetItem* cell = item(row, column);
        return cell ? cell->text().trimmed() : QString();
    };
    const auto header = [this](int column) { return horizontalHeaderItem(column)->text(); };
    const auto whole = [&](int column) {
        bool ok = false;
        const int value = text(column).toInt(&ok);
        if (!ok)
            throw Error(tr("Panel row %1: %2 \"%3\" is not a whole number")
                            .arg(row + 1)
                            .arg(header(column), text(column))
                            .toStdString());
        return value;
    };
    PanelSpec panel;
    panel.name = text(Name).toStdString();
    panel.frameId = whole(Frame);
    panel.rect = PixelRect{whole(X), whole(Y), whole(Width), whole(Height)};
    panel.reflectanceFile = text(SpectrumFile).toStdString();
    if (panel.reflectanceFile.empty()) {
        bool ok = false;
        const double reflectance = text(Reflectance).toDouble(&ok);
        if (!ok)
            throw Error(tr("Panel row %1: give the reflectance (a fraction such as 0.99) or a spectrum file; "
                           "\"%2\" is not a number")
                            .arg(row + 1)
                            .arg(text(Reflectance))
                            .toStdString());
        panel.reflectance = reflectance;
    }
    return panel;
}

PanelsFile PanelTable::panels(const std::filesystem::path& file) const {
    PanelsFile result;
    result.file = file;
    const std::filesystem::path folder = file.empty() ? std::filesystem::path() : file.parent_path();
    for (int row = 0; row < rowCount(); ++row) {
        PanelSpec panel = rowPanel(row);
        // Portable where it can be: a spectrum beside the panels file is written relative to it.
        if (!folder.empty() && panel.reflectanceFile.is_absolute()) {
            const std::filesystem::path relative = panel.reflectanceFile.lexically_relative(folder);
            if (!relative.empty() && *relative.begin() != "..") panel.reflectanceFile = relative;
        }
        result.panels.push_back(std::move(panel));
    }
    return result;
}

std::vector<ImageView::Outline> PanelTable::outlinesOn(int frameId) const {
    std::vector<ImageView::Outline> outlines;
    for (int row = 0; row < rowCount(); ++row) {
        try {
            const PanelSpec panel = rowPanel(row);
            if (panel.frameId == frameId)
                outlines.push_back({QRect(panel.rect.x, panel.rect.y, panel.rect.width, panel.rect.height),
                                    QString::fromStdString(panel.name)});
        } catch (const Error&) {
            // a row being edited: drawn once it reads
        }
    }
    return outlines;
}

QString PanelTable::freshName() const {
    for (int n = rowCount() + 1;; ++n) {
        const QString name = tr("panel %1").arg(n);
        bool taken = false;
        for (int row = 0; row < rowCount(); ++row)
            taken = taken || (item(row, Name) && item(row, Name)->text() == name);
        if (!taken) return name;
    }
}

}  // namespace spectramap::gui
