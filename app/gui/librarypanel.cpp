#include "librarypanel.h"

#include <QAction>
#include <QColorDialog>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QListWidget>
#include <QPainter>
#include <QToolButton>
#include <QVBoxLayout>

#include "labeloverlay.h"
#include "librarydocument.h"

namespace spectramap::gui {

namespace {
QIcon swatch(Rgb8 colour) {
    QPixmap pixmap(16, 16);
    pixmap.fill(Qt::transparent);
    QPainter painter(&pixmap);
    painter.setPen(QColor(60, 60, 60));
    painter.setBrush(toQColor(colour));
    painter.drawRect(1, 1, 13, 13);
    return QIcon(pixmap);
}

QToolButton* toolButton(const QString& text, const QString& tip, QWidget* parent) {
    auto* button = new QToolButton(parent);
    button->setText(text);
    button->setToolTip(tip);
    button->setAutoRaise(true);
    return button;
}
}  // namespace

LibraryPanel::LibraryPanel(LibraryDocument* document, QWidget* parent)
    : QWidget(parent), document_(document) {
    list_ = new QListWidget(this);
    list_->setObjectName("LibraryList");
    list_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    colourButton_ = toolButton(tr("Colour"), tr("Change the class colour"), this);
    labelButton_ = toolButton(tr("Label"), tr("Change the instanceLabel path (e.g. landscape/water)"), this);
    deleteButton_ = toolButton(tr("Delete"), tr("Delete the class (undo with Edit > Undo)"), this);
    auto* importButton = toolButton(tr("Import..."),
                                    tr("Add classes from a library file (JSON, ENVI .sli, "
                                       "USGS, ECOSTRESS, CSV)"),
                                    this);
    auto* exportButton = toolButton(tr("Export..."), tr("Write the library as JSON or ENVI .sli"), this);
    auto* buttons = new QHBoxLayout;
    buttons->setContentsMargins(0, 0, 0, 0);
    for (QToolButton* b : {colourButton_, labelButton_, deleteButton_, importButton, exportButton})
        buttons->addWidget(b);
    buttons->addStretch();
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(list_);
    layout->addLayout(buttons);
    connect(document_, &LibraryDocument::changed, this, &LibraryPanel::refresh);
    connect(list_, &QListWidget::itemChanged, this, &LibraryPanel::itemEdited);
    connect(list_, &QListWidget::currentRowChanged, this, &LibraryPanel::updateButtons);
    connect(colourButton_, &QToolButton::clicked, this, &LibraryPanel::recolourSelected);
    connect(labelButton_, &QToolButton::clicked, this, &LibraryPanel::editLabelOfSelected);
    connect(deleteButton_, &QToolButton::clicked, this, &LibraryPanel::deleteSelected);
    // The Delete key in the list deletes the selected class, as in any list a user edits (undoable).
    auto* deleteAction = new QAction(tr("Delete Class"), list_);
    deleteAction->setShortcuts({QKeySequence(QKeySequence::Delete), QKeySequence(Qt::Key_Backspace)});
    deleteAction->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    list_->addAction(deleteAction);
    // A rename in progress keeps its keys: the line editor takes Delete and Backspace (ShortcutOverride).
    connect(deleteAction, &QAction::triggered, this, &LibraryPanel::deleteSelected);
    connect(importButton, &QToolButton::clicked, this, &LibraryPanel::importRequested);
    connect(exportButton, &QToolButton::clicked, this, &LibraryPanel::exportRequested);
    refresh();
}

int LibraryPanel::selectedClassId() const {
    const QListWidgetItem* item = list_->currentItem();
    return item ? item->data(Qt::UserRole).toInt() : 0;
}

bool LibraryPanel::selectClass(int classId) {
    for (int i = 0; i < list_->count(); ++i) {
        if (list_->item(i)->data(Qt::UserRole).toInt() == classId) {
            list_->setCurrentRow(i);
            return true;
        }
    }
    return false;
}

void LibraryPanel::refresh() {
    const int selected = selectedClassId();
    refreshing_ = true;
    list_->clear();
    for (const SpectralClass& cls : document_->library().classes()) {
        auto* item = new QListWidgetItem(swatch(cls.colour), QString::fromStdString(cls.name), list_);
        item->setFlags(item->flags() | Qt::ItemIsEditable);
        item->setData(Qt::UserRole, cls.id);
        const QString label =
            cls.instanceLabel.empty() ? tr("(no label path)") : QString::fromStdString(cls.instanceLabel);
        item->setToolTip(tr("%1\nid %2, %3 spectrum(s)\n%4")
                             .arg(QString::fromStdString(cls.name))
                             .arg(cls.id)
                             .arg(cls.spectra.size())
                             .arg(label));
    }
    refreshing_ = false;
    if (selected) selectClass(selected);
    updateButtons();
}

void LibraryPanel::itemEdited(QListWidgetItem* item) {
    if (refreshing_) return;
    const int id = item->data(Qt::UserRole).toInt();
    try {
        document_->rename(id, item->text());
    } catch (const std::exception& e) {
        emit editFailed(QString::fromStdString(e.what()));
        refresh();  // back to the library's name
    }
}

void LibraryPanel::updateButtons() {
    const bool any = selectedClassId() != 0;
    colourButton_->setEnabled(any);
    labelButton_->setEnabled(any);
    deleteButton_->setEnabled(any);
}

void LibraryPanel::recolourSelected() {
    const SpectralClass* cls = document_->library().findById(selectedClassId());
    if (!cls) return;
    const QColor chosen = QColorDialog::getColor(toQColor(cls->colour), this,
                                                 tr("Colour of %1").arg(QString::fromStdString(cls->name)));
    if (!chosen.isValid()) return;
    document_->recolour(cls->id, toRgb8(chosen));
}

void LibraryPanel::editLabelOfSelected() {
    const SpectralClass* cls = document_->library().findById(selectedClassId());
    if (!cls) return;
    bool ok = false;
    const int id = cls->id;
    const QString label =
        QInputDialog::getText(this, tr("Label path"),
                              tr("instanceLabel path of %1 (e.g. landscape/vegetation/grass):")
                                  .arg(QString::fromStdString(cls->name)),
                              QLineEdit::Normal, QString::fromStdString(cls->instanceLabel), &ok);
    if (ok) document_->setInstanceLabel(id, label);
}

void LibraryPanel::deleteSelected() {
    const int id = selectedClassId();
    if (id) document_->removeClass(id);
}

}  // namespace spectramap::gui
