#pragma once
// The accuracy dialogs' large figure labels and their number format ("–" for an undefined figure).
#include <QString>

class QLabel;

namespace spectramap::gui {

QLabel* makeFigureLabel(const QString& objectName);
QString figureText(double value, int decimals = 3);

}  // namespace spectramap::gui
