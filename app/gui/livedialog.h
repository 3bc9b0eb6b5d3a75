#pragma once
// Asks what to map live from: a camera-source plugin (from the registry), what it opens (a recording
// folder or file), the plugin's own settings (a form of the options it declares for what it opens) and the
// pace of a replay.
#include <QDialog>

#include <string>
#include <vector>

#include "source/sourcerequest.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QSpinBox;

namespace spectramap {
class PluginRegistry;
}

namespace spectramap::gui {

class SourceOptionsForm;

struct LiveChoice {
    std::string sourceId;
    SourceRequest request;
    std::size_t queueCapacity = 2;
};

class LiveDialog : public QDialog {
    Q_OBJECT
  public:
    LiveDialog(const PluginRegistry& registry, const QString& suggestedPath, QWidget* parent = nullptr);
    LiveChoice choice() const;
    QComboBox* sourceCombo() const { return source_; }
    QComboBox* targetCombo() const { return target_; }
    SourceOptionsForm* sourceOptionsForm() const { return options_; }

  private:
    void showSourceOptions();

    const PluginRegistry& registry_;
    QComboBox* source_ = nullptr;
    SourceOptionsForm* options_ = nullptr;
    QComboBox* target_ = nullptr;
    QLineEdit* path_ = nullptr;
    QComboBox* timing_ = nullptr;
    QDoubleSpinBox* rate_ = nullptr;
    QCheckBox* loop_ = nullptr;
    QSpinBox* queue_ = nullptr;
    std::string shownSourceId_;           // the plugin whose options the form shows
    std::vector<std::string> shownKeys_;  // the options it shows
    SourceOptions typed_;                 // their values, kept while another target hides some
};

}  // namespace spectramap::gui
