#include "addclassdialog.h"

#include <algorithm>

#include <QColorDialog>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace spectramap::gui {

AddClassDialog::AddClassDialog(const NewClassInfo& suggestion, QWidget* parent) : QDialog(parent) {
    setWindowTitle(tr("Add Class from Pixel"));
    name_ = new QLineEdit(suggestion.name, this);
    instanceLabel_ = new QLineEdit(suggestion.instanceLabel, this);
    instanceLabel_->setPlaceholderText(tr("landscape/water"));
    colourButton_ = new QPushButton(this);
    setColour(suggestion.colour);
    connect(colourButton_, &QPushButton::clicked, this, [this] {
        const QColor chosen = QColorDialog::getColor(colour_, this, tr("Class colour"));
        if (chosen.isValid()) setColour(chosen);
    });
    window_ = new QComboBox(this);
    for (int n : {1, 3, 5})
        window_->addItem(n == 1 ? tr("the pixel itself") : tr("mean of %1 x %1 pixels").arg(n), n);
    window_->setCurrentIndex(std::max(0, window_->findData(suggestion.windowPx)));
    window_->setToolTip(tr("On calibrated frames the weak bands carry more noise: a 3 x 3 mean keeps most of it "
                           "out of the class"));
    auto* form = new QFormLayout;
    form->addRow(tr("Name"), name_);
    form->addRow(tr("Colour"), colourButton_);
    form->addRow(tr("Instance label"), instanceLabel_);
    form->addRow(tr("Spectrum"), window_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(name_, &QLineEdit::textChanged, this, [this, buttons](const QString& text) {
        buttons->button(QDialogButtonBox::Ok)->setEnabled(!text.trimmed().isEmpty());
    });
    buttons->button(QDialogButtonBox::Ok)->setEnabled(!name_->text().trimmed().isEmpty());
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(buttons);
}

void AddClassDialog::setColour(const QColor& colour) {
    colour_ = colour;
    QPixmap swatch(32, 14);
    swatch.fill(colour);
    colourButton_->setIcon(QIcon(swatch));
    colourButton_->setText(colour.name());
}

NewClassInfo AddClassDialog::info() const {
    return {name_->text().trimmed(), colour_, instanceLabel_->text().trimmed(), window_->currentData().toInt()};
}

std::optional<NewClassInfo> AddClassDialog::ask(const NewClassInfo& suggestion, QWidget* parent) {
    AddClassDialog dialog(suggestion, parent);
    if (dialog.exec() != QDialog::Accepted) return std::nullopt;
    return dialog.info();
}

}  // namespace spectramap::gui
