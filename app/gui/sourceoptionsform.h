#pragma once
// The settings form of a camera-source plugin, built from the options its metadata declares (the QGIS
// provider source-select idea without plugin GUI code): a choice is a combo box, a yes/no a check box, a path
// or a folder a line edit with Browse (a file or a folder dialog), a number or text a line edit with the unit
// beside it; each shows the default and the plugin's description in the user's language. The registry checks
// the values when the source opens, so a bad value comes back as the plugin's own error message.
#include <QWidget>

#include <functional>
#include <string>
#include <vector>

#include "plugin/sourceoptions.h"

class QFormLayout;

namespace spectramap::gui {

class SourceOptionsForm : public QWidget {
    Q_OBJECT
  public:
    explicit SourceOptionsForm(QWidget* parent = nullptr);

    // Replaces the form with one row per declared option, each at its default.
    void setDeclaration(const std::vector<SourceOptionInfo>& declared);
    int rowCount() const { return static_cast<int>(fields_.size()); }
    // The field of an option (a QComboBox, QCheckBox or QLineEdit), nullptr when none is declared.
    QWidget* field(const std::string& key) const;

    // Every option with a value: the choices and yes/no always, text fields unless left empty.
    SourceOptions values() const;
    // Sets the fields of the options given (what values() gave, remembered); a key not declared, or a choice
    // not allowed, is passed over: the declaration may have changed since. Others keep their value.
    void setValues(const SourceOptions& values);

  signals:
    void edited();  // a field's value changed

  private:
    struct Field {
        std::string key;
        QWidget* widget = nullptr;
        std::function<std::string()> value;  // empty: unset
        std::function<void(const std::string&)> setValue;
    };
    QFormLayout* form_ = nullptr;
    std::vector<Field> fields_;
};

}  // namespace spectramap::gui
