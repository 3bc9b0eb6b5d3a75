#pragma once
// Asks what to map live from: a camera-source plugin (from the registry), what it opens (a recording
// folder or file; a camera's settings come with the Cuvis plugin) and the pace of a replay.
#include <QDialog>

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

  private:
    QComboBox* source_ = nullptr;
    QComboBox* target_ = nullptr;
    QLineEdit* path_ = nullptr;
    QComboBox* timing_ = nullptr;
    QDoubleSpinBox* rate_ = nullptr;
    QCheckBox* loop_ = nullptr;
    QSpinBox* queue_ = nullptr;
};

}  // namespace spectramap::gui
