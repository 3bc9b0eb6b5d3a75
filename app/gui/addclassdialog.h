#pragma once
// Asks for the name, colour and instanceLabel of a class made from a picked pixel.
#include <QColor>
#include <QDialog>

#include <optional>

class QComboBox;
class QLineEdit;
class QPushButton;

namespace spectramap::gui {

struct NewClassInfo {
    QString name;
    QColor colour;
    QString instanceLabel;  // hierarchy path, "landscape/water"
    int windowPx = 1;       // the spectrum: the mean of this odd N x N window around the pixel
};

class AddClassDialog : public QDialog {
    Q_OBJECT
  public:
    explicit AddClassDialog(const NewClassInfo& suggestion, QWidget* parent = nullptr);
    NewClassInfo info() const;

    // Runs the dialog modally; nothing when the user cancels.
    static std::optional<NewClassInfo> ask(const NewClassInfo& suggestion, QWidget* parent);

  private:
    void setColour(const QColor& colour);

    QLineEdit* name_ = nullptr;
    QLineEdit* instanceLabel_ = nullptr;
    QPushButton* colourButton_ = nullptr;
    QComboBox* window_ = nullptr;
    QColor colour_;
};

}  // namespace spectramap::gui
