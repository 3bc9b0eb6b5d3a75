#pragma once
// File > Import Flight...: the frames, a folder (cubes + telemetry.csv, the camera's time and GPS) or a
// camera session file (.cu3s, its own record read through the session plugin, with that plugin's settings
// asked for in a form built from what it declares), and the drone's flight log (PX4 ULog, ArduPilot
// DataFlash, a DJI flight record CSV or a CSV with named columns) into a flight file, as `spectramap-cli
// flight import` does, with every option of it: DEM, the camera clock's offset (given, or estimated within a
// search range), the longest log gap, the camera's mounting (boresight, gimbal), the field of view, strict.
// Preview runs the import off the GUI thread and shows the time offset and how it was found, the log's format
// and warnings, the frames kept and those left out (id and reason), the height source, and on the dialog's
// map canvas the log's track and each kept frame's footprint, before any processing. Save Flight... writes
// the flight (atomically) and hands its path to the window, which opens it as File > Open Flight does. Not
// modal; the inputs are remembered.
#include <QDialog>

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <optional>

#include "importflightpreview.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QRadioButton;
class QTableWidget;
class QWidget;

namespace spectramap {
class PluginRegistry;
}

namespace spectramap::gui {

class BackgroundJob;
class MapCanvas;
class SourceOptionsForm;

class ImportFlightDialog : public QDialog {
    Q_OBJECT
  public:
    // The registry reads sessions (the window's); without one the dialog scans the default plugin path.
    explicit ImportFlightDialog(QWidget* parent = nullptr,
                                std::shared_ptr<const PluginRegistry> registry = nullptr);
    ~ImportFlightDialog() override;

    using ErrorSink = std::function<void(const QString& title, const QString& message)>;
    void setErrorSink(ErrorSink errors) { errors_ = std::move(errors); }
    // Where Save Flight... writes; the default asks with a file dialog. Tests answer themselves.
    using SavePathPrompt = std::function<QString(const QString& suggested)>;
    void setSavePathPrompt(SavePathPrompt prompt) { savePrompt_ = std::move(prompt); }

    // The form as a request; throws Error naming the field that is missing or does not read.
    ImportFlightRequest request() const;

    // Preview: starts the import (false, with the error shown, when the form does not read).
    bool preview();
    // Save Flight...: asks where (the prompt) and saves there.
    bool saveWithPrompt();
    // Writes the previewed import to path off the GUI thread; saved(path) follows. false without a current
    // preview (none yet, or the inputs changed since).
    bool save(const QString& path);
    bool isBusy() const;
    bool waitForIdle(int timeoutMs = -1);  // runs the event loop until the preview or save ended
    const std::optional<ImportFlightPreview>& result() const { return preview_; }
    bool isPreviewCurrent() const { return preview_.has_value() && !stale_; }

    QLineEdit* framesEdit() const { return frames_; }  // a frames folder or a session file
    // A session's plugin settings, shown while the frames are a session; the form is empty (and the hint
    // says why) when the session plugin is not loaded.
    QWidget* sessionBox() const { return sessionBox_; }
    SourceOptionsForm* sessionOptionsForm() const { return sessionForm_; }
    QLabel* sessionHintLabel() const { return sessionHint_; }
    QLineEdit* logEdit() const { return log_; }
    QComboBox* logColumnsCombo() const { return columnsMode_; }  // detect (DJI preset) / named columns
    QLineEdit* logColumnEdit(const std::string& role) const;     // time, lat, lon, alt, yaw, height, ...
    QLineEdit* demEdit() const { return dem_; }
    QRadioButton* estimateOffsetButton() const { return estimate_; }
    QRadioButton* givenOffsetButton() const { return given_; }
    QDoubleSpinBox* searchSpin() const { return search_; }
    QDoubleSpinBox* offsetSpin() const { return offset_; }
    QDoubleSpinBox* maxGapSpin() const { return maxGap_; }
    std::array<QDoubleSpinBox*, 3> boresightSpins() const { return boresight_; }  // yaw, pitch, roll
    QCheckBox* gimbalCheck() const { return gimbal_; }
    QCheckBox* fovCheck() const { return fovGiven_; }
    QDoubleSpinBox* fovSpin() const { return fov_; }
    QCheckBox* strictCheck() const { return strict_; }
    QPushButton* previewButton() const { return previewButton_; }
    QPushButton* saveButton() const { return saveButton_; }
    QLabel* offsetLabel() const { return offsetText_; }
    QLabel* framesLabel() const { return framesText_; }
    QLabel* logLabel() const { return logText_; }
    QLabel* trackLabel() const { return trackText_; }
    QLabel* heightLabel() const { return heightText_; }
    QLabel* statusLabel() const { return status_; }
    QTableWidget* leftOutTable() const { return leftOut_; }
    QListWidget* messageList() const { return messages_; }  // the log's and the track's warnings, notes
    MapCanvas* mapCanvas() const { return canvas_; }

  signals:
    void previewed();                 // a preview ended (result() or the error in statusLabel())
    void saved(const QString& path);  // the flight file was written

  private:
    void buildForm(QWidget* formParent);
    void restoreSettings();
    void rememberSettings() const;
    void showPreview(ImportFlightPreview preview);
    void showError(const QString& title, const QString& message);
    void inputsEdited();
    void updateEnabled();
    void browseFile(QLineEdit* edit, const QString& title, const QString& filter);
    void buildSessionBox(QWidget* parent);
    bool framesAreSession() const;

    std::shared_ptr<const PluginRegistry> registry_;
    ErrorSink errors_;
    SavePathPrompt savePrompt_;
    BackgroundJob* job_ = nullptr;
    std::optional<ImportFlightPreview> preview_;
    bool stale_ = false;  // the inputs changed since the preview

    QLineEdit* frames_ = nullptr;
    QWidget* sessionBox_ = nullptr;
    SourceOptionsForm* sessionForm_ = nullptr;
    QLabel* sessionHint_ = nullptr;
    QLineEdit* log_ = nullptr;
    QComboBox* columnsMode_ = nullptr;
    QWidget* columnsBox_ = nullptr;
    std::map<std::string, QLineEdit*> columns_;
    QLineEdit* dem_ = nullptr;
    QRadioButton* estimate_ = nullptr;
    QRadioButton* given_ = nullptr;
    QDoubleSpinBox* search_ = nullptr;
    QDoubleSpinBox* offset_ = nullptr;
    QDoubleSpinBox* maxGap_ = nullptr;
    std::array<QDoubleSpinBox*, 3> boresight_{};
    QCheckBox* gimbal_ = nullptr;
    QCheckBox* fovGiven_ = nullptr;
    QDoubleSpinBox* fov_ = nullptr;
    QCheckBox* strict_ = nullptr;
    QPushButton* previewButton_ = nullptr;
    QPushButton* saveButton_ = nullptr;
    QLabel* status_ = nullptr;
    QLabel* logText_ = nullptr;
    QLabel* offsetText_ = nullptr;
    QLabel* trackText_ = nullptr;
    QLabel* framesText_ = nullptr;
    QLabel* heightText_ = nullptr;
    QTableWidget* leftOut_ = nullptr;
    QListWidget* messages_ = nullptr;
    MapCanvas* canvas_ = nullptr;
};

}  // namespace spectramap::gui
