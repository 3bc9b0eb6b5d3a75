#pragma once
// Pieces the accuracy tabs (frame and map) share: the large figure labels and their number format ("–" for
// an undefined figure), the row of figures with captions, the truth path row with its Browse button, and
// the CSV export.
#include <QString>
#include <QStringList>

#include <functional>
#include <utility>
#include <vector>

class QGridLayout;
class QHBoxLayout;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QTableWidget;
class QWidget;

namespace spectramap::gui {

QLabel* makeFigureLabel(const QString& objectName);
QString figureText(double value, int decimals = 3);
// Each figure above its caption, side by side.
QGridLayout* figureRow(const std::vector<std::pair<QString, QLabel*>>& figures);
// `edit` beside a Browse... button that opens a label raster into it (dialog title `title`).
QHBoxLayout* truthPathRow(QLineEdit* edit, const QString& title);
// The run row: Evaluate, Cancel (disabled until a run goes), a busy bar (hidden) and the message.
struct RunRow {
    QPushButton* evaluate = nullptr;
    QPushButton* cancel = nullptr;
    QProgressBar* progress = nullptr;
    QLabel* message = nullptr;
    QHBoxLayout* layout = nullptr;
};
// Object names: `prefix` + "evaluate", "cancel", "message" (camel-cased when prefix is not empty).
RunRow makeRunRow(const QString& evaluateText, const QString& prefix = {});

// A read-only per-class table with these column headers, the first column stretched.
QTableWidget* makeFiguresTable(const QString& objectName, const QStringList& headers);
// "Export CSV...", disabled until there are figures; asks for a path (dialog title `title`) and hands it on.
QPushButton* makeExportButton(const QString& objectName, const QString& title,
                              std::function<void(const QString& path)> exportTo);
// Writes `csv` to `path` through the staged writer (writeFileAtomically): the error to show, empty when it
// was written.
QString writeFiguresCsv(const QString& path, const QString& csv);

}  // namespace spectramap::gui
