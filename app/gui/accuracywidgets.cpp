#include "accuracywidgets.h"

#include <QCoreApplication>
#include <QFileDialog>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>

#include <cmath>
#include <string_view>

#include "util/atomicfile.h"
#include "util/error.h"

namespace spectramap::gui {

namespace {
// lupdate files a free tr() call in this namespace under the context "spectramap::gui" (it cannot see this
// helper), so the strings are looked up there too: otherwise their translations would never be found.
QString tr(const char* text) {
    return QCoreApplication::translate("spectramap::gui", text);
}
}  // namespace

QLabel* makeFigureLabel(const QString& objectName) {
    auto* label = new QLabel(QStringLiteral("–"));
    label->setObjectName(objectName);
    QFont font = label->font();
    font.setPointSizeF(font.pointSizeF() * 1.6);
    font.setBold(true);
    label->setFont(font);
    label->setAlignment(Qt::AlignCenter);
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    return label;
}

QString figureText(double value, int decimals) {
    return std::isnan(value) ? QStringLiteral("–") : QString::number(value, 'f', decimals);
}

QGridLayout* figureRow(const std::vector<std::pair<QString, QLabel*>>& figures) {
    auto* grid = new QGridLayout;
    int column = 0;
    for (const auto& [caption, label] : figures) {
        auto* captionLabel = new QLabel(caption);
        captionLabel->setAlignment(Qt::AlignCenter);
        grid->addWidget(label, 0, column);
        grid->addWidget(captionLabel, 1, column++);
    }
    return grid;
}

QHBoxLayout* truthPathRow(QLineEdit* edit, const QString& title) {
    auto* browse = new QPushButton(tr("&Browse..."));
    QObject::connect(browse, &QPushButton::clicked, edit, [edit, title] {
        const QString path =
            QFileDialog::getOpenFileName(edit->window(), title, edit->text(),
                                         tr("Label rasters (*.tif *.tiff *.hdr *.img);;All files (*)"));
        if (!path.isEmpty()) edit->setText(path);
    });
    auto* row = new QHBoxLayout;
    row->addWidget(edit, 1);
    row->addWidget(browse);
    return row;
}

RunRow makeRunRow(const QString& evaluateText, const QString& prefix) {
    const auto name = [&](QString part) {
        if (!prefix.isEmpty()) part[0] = part[0].toUpper();
        return prefix + part;
    };
    RunRow row;
    row.evaluate = new QPushButton(evaluateText);
    row.evaluate->setObjectName(name("evaluate"));
    row.cancel = new QPushButton(tr("&Cancel"));
    row.cancel->setObjectName(name("cancel"));
    row.cancel->setEnabled(false);
    row.progress = new QProgressBar;
    row.progress->setRange(0, 0);  // busy indicator: the work reports no overall progress
    row.progress->setMaximumWidth(160);
    row.progress->setTextVisible(false);
    row.progress->setVisible(false);
    row.message = new QLabel;
    row.message->setObjectName(name("message"));
    row.message->setWordWrap(true);
    row.message->setTextInteractionFlags(Qt::TextSelectableByMouse);
    row.layout = new QHBoxLayout;
    row.layout->addWidget(row.evaluate);
    row.layout->addWidget(row.cancel);
    row.layout->addWidget(row.progress);
    row.layout->addWidget(row.message, 1);
    return row;
}

QTableWidget* makeFiguresTable(const QString& objectName, const QStringList& headers) {
    auto* table = new QTableWidget(0, static_cast<int>(headers.size()));
    table->setObjectName(objectName);
    table->setHorizontalHeaderLabels(headers);
    table->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    table->verticalHeader()->setVisible(false);
    table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table->setAlternatingRowColors(true);
    return table;
}

QPushButton* makeExportButton(const QString& objectName, const QString& title,
                              std::function<void(const QString& path)> exportTo) {
    auto* button = new QPushButton(tr("E&xport CSV..."));
    button->setObjectName(objectName);
    button->setEnabled(false);
    QObject::connect(button, &QPushButton::clicked, button, [button, title, exportTo] {
        const QString path = QFileDialog::getSaveFileName(button->window(), title, {}, tr("CSV (*.csv)"));
        if (!path.isEmpty()) exportTo(path);
    });
    return button;
}

QString writeFiguresCsv(const QString& path, const QString& csv) {
    const QByteArray data = csv.toUtf8();
    if (data.isEmpty()) return tr("Nothing to export yet: evaluate first.");
    try {
        writeFileAtomically(path.toStdString(),
                            std::string_view(data.constData(), static_cast<std::size_t>(data.size())));
    } catch (const Error& e) {
        return tr("Cannot write the figures: %1").arg(QString::fromStdString(e.what()));
    }
    return {};
}

}  // namespace spectramap::gui
