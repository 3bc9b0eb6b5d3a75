#include "pluginsdialog.h"

#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

#include "plugin/pluginregistry.h"
#include "plugintexts.h"

namespace spectramap::gui {

PluginsDialog::PluginsDialog(const PluginRegistry& registry, QWidget* parent) : QDialog(parent) {
    setWindowTitle(tr("About Plugins"));
    const auto& records = registry.records();
    table_ = new QTableWidget(static_cast<int>(records.size()), 6, this);
    table_->setHorizontalHeaderLabels(
        {tr("Id"), tr("Name"), tr("Version"), tr("Status"), tr("Reason"), tr("File")});
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->setVisible(false);
    for (int row = 0; row < static_cast<int>(records.size()); ++row) {
        const PluginRecord& r = records[row];
        const QStringList cells{
            QString::fromStdString(r.id),      pluginName(r),
            QString::fromStdString(r.version), QString::fromStdString(pluginStatusName(r.status)),
            QString::fromStdString(r.reason),  QString::fromStdString(r.file)};
        for (int column = 0; column < cells.size(); ++column) {
            auto* item = new QTableWidgetItem(cells[column]);
            item->setToolTip(column == 1 ? pluginDescription(r) : cells[column]);
            table_->setItem(row, column, item);
        }
    }
    table_->resizeColumnsToContents();
    table_->horizontalHeader()->setStretchLastSection(true);
    QStringList folders;
    for (const auto& folder : registry.searchPath()) folders << QString::fromStdString(folder.string());
    auto* path = new QLabel(tr("Search path: %1").arg(folders.join(QStringLiteral(", "))), this);
    path->setWordWrap(true);
    path->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(table_, 1);
    layout->addWidget(path);
    layout->addWidget(buttons);
    resize(900, 320);
}

}  // namespace spectramap::gui
