#include "figurelabel.h"

#include <QLabel>

#include <cmath>

namespace spectramap::gui {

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

}  // namespace spectramap::gui
