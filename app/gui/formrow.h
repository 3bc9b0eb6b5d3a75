#pragma once
// A QFormLayout row whose field is a layout (a line edit with a Browse button): QFormLayout gives a label a
// buddy only when the field is a widget, and a label without a buddy shows its mnemonic '&' as text.
#include <QFormLayout>
#include <QLabel>

namespace spectramap::gui {

inline void addFormRow(QFormLayout* form, const QString& text, QLayout* field, QWidget* buddy) {
    auto* label = new QLabel(text, form->parentWidget());
    label->setBuddy(buddy);
    form->addRow(label, field);
}

}  // namespace spectramap::gui
