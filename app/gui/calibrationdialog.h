#pragma once
// Tools > Calibration...: from raw counts to reflectance for the open flight. The dark source (a dark cube,
// or none), the white source (a white-reference cube with its exposure and its panel's reflectance, a
// constant or a spectrum file) and/or reference panels in the frames (a table; a rectangle drawn on the shown
// frame adds one; panels.json loads and saves it). Compute builds the calibration (buildCalibration, off the
// GUI thread, as `spectramap-cli calibrate` does) and shows its warnings or error and the gain per band
// (offset and residuals for an empirical line); Apply hands it to the window, which puts it in the flight and
// saves the flight file. Not modal: the frame view stays usable for drawing panels.
#include <QDialog>
#include <QJsonObject>

#include <functional>
#include <optional>
#include <vector>

#include "imageview.h"
#include "source/flightcalibration.h"

class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QRadioButton;

namespace spectramap::gui {

class BackgroundJob;
class CalibrationPlot;
class PanelTable;

class CalibrationDialog : public QDialog {
    Q_OBJECT
  public:
    // wavelengthsNm: the flight's bands (for the plot; may be empty). inputs: what the session remembers
    // (calibrationinputsjson.h; ignored when it names another flight).
    CalibrationDialog(const Flight& flight, std::vector<double> wavelengthsNm, const QJsonObject& inputs,
                      QWidget* parent = nullptr);
    ~CalibrationDialog() override;

    using ApplyHandler = std::function<bool(const StoredCalibration& calibration)>;
    using ErrorSink = std::function<void(const QString& title, const QString& message)>;
    void setApplyHandler(ApplyHandler handler) { apply_ = std::move(handler); }
    void setErrorSink(ErrorSink errors) { errors_ = std::move(errors); }
    // Reads the panels' frames that live in a camera session (MainWindow::sessionFrameReader).
    using SessionFramesFactory = std::function<std::shared_ptr<SessionFrameReader>()>;
    void setSessionFrames(SessionFramesFactory factory) { sessionFrames_ = std::move(factory); }

    // The form as inputs; throws Error naming the field or panel row that does not read.
    CalibrationInputs inputs() const;
    QJsonObject inputsJson() const;  // for the session (calibrationinputsjson.h)

    // Compute: starts building the calibration (false, with the error shown, when the form does not read).
    bool compute();
    bool isComputing() const;
    bool waitForCompute(int timeoutMs = -1);  // runs the event loop until the build ended
    const std::optional<CalibrationBuild>& result() const { return result_; }
    bool applyResult();  // Apply: false without a result or when the window refused it

    // A rectangle drawn on frame `frameId` becomes a panel row (named, reflectance as the white constant).
    void addDrawnPanel(int frameId, const QRect& pixels);
    bool loadPanels(const QString& path);
    bool savePanels(const QString& path);
    std::vector<ImageView::Outline> outlinesOn(int frameId) const;

    QLineEdit* darkEdit() const { return darkEdit_; }
    QLineEdit* whiteEdit() const { return whiteEdit_; }
    QDoubleSpinBox* whiteExposureSpin() const { return whiteExposure_; }
    QRadioButton* whiteConstantButton() const { return whiteConstant_; }
    QRadioButton* whiteSpectrumButton() const { return whiteSpectrum_; }
    QDoubleSpinBox* whiteReflectanceSpin() const { return whiteReflectance_; }
    QLineEdit* whiteSpectrumEdit() const { return whiteSpectrumEdit_; }
    PanelTable* panelTable() const { return panels_; }
    QPushButton* drawButton() const { return drawButton_; }
    QPushButton* computeButton() const { return computeButton_; }
    QPushButton* applyButton() const { return applyButton_; }
    QListWidget* messageList() const { return messages_; }  // warnings and errors of the last compute
    QLabel* summaryLabel() const { return summary_; }
    CalibrationPlot* plot() const { return plot_; }

  signals:
    void drawPanelRequested();  // the window lets the user drag a rectangle on the shown frame
    void panelsChanged();       // outlines to redraw
    void computed();            // a build ended (result() or the error in messageList())
    void applied();

  private:
    void restore(const QJsonObject& inputs);
    void showBuild(const CalibrationBuild& build);
    void showError(const QString& message);
    void addMessage(const QString& text, bool error);
    void browse(QLineEdit* edit, const QString& title, const QString& filter);
    void inputsEdited();

    Flight flight_;
    std::vector<double> wavelengthsNm_;
    ApplyHandler apply_;
    ErrorSink errors_;
    SessionFramesFactory sessionFrames_;
    BackgroundJob* job_ = nullptr;
    std::optional<CalibrationBuild> result_;
    QString panelsFile_;  // where the panels were loaded from or saved to

    QLineEdit* darkEdit_ = nullptr;
    QLineEdit* whiteEdit_ = nullptr;
    QDoubleSpinBox* whiteExposure_ = nullptr;
    QRadioButton* whiteConstant_ = nullptr;
    QRadioButton* whiteSpectrum_ = nullptr;
    QDoubleSpinBox* whiteReflectance_ = nullptr;
    QLineEdit* whiteSpectrumEdit_ = nullptr;
    PanelTable* panels_ = nullptr;
    QPushButton* drawButton_ = nullptr;
    QPushButton* computeButton_ = nullptr;
    QPushButton* applyButton_ = nullptr;
    QListWidget* messages_ = nullptr;
    QLabel* summary_ = nullptr;
    CalibrationPlot* plot_ = nullptr;
};

}  // namespace spectramap::gui
