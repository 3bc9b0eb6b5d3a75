#include "calibrationdialog.h"

#include <QApplication>
#include <QButtonGroup>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QRadioButton>
#include <QStyle>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>

#include "backgroundjob.h"
#include "calibrationinputsjson.h"
#include "calibrationplot.h"
#include "formrow.h"
#include "paneltable.h"
#include "util/error.h"

namespace spectramap::gui {

namespace {
constexpr double kDefaultWhiteReflectance = 0.99;

QString fileName(const std::filesystem::path& path) {
    return QString::fromStdString(path.filename().string());
}

// A line edit with a Browse button, as one row of a form.
QHBoxLayout* fileRow(QLineEdit* edit, QToolButton* browse) {
    auto* row = new QHBoxLayout;
    row->setContentsMargins(0, 0, 0, 0);
    row->addWidget(edit, 1);
    row->addWidget(browse);
    return row;
}
}  // namespace

CalibrationDialog::CalibrationDialog(const Flight& flight, std::vector<double> wavelengthsNm,
                                     const QJsonObject& inputs, QWidget* parent)
    : QDialog(parent), flight_(flight), wavelengthsNm_(std::move(wavelengthsNm)) {
    setObjectName("CalibrationDialog");
    setWindowTitle(
        tr("Calibration - %1")
            .arg(QString::fromStdString(flight_.name.empty() ? flight_.file.string() : flight_.name)));
    job_ = new BackgroundJob(this);
    job_->setDetachOnDestroy(true);  // the build owns its copies of the flight and the inputs
    const QString cubeFilter = tr("Cubes (*.hdr *.img *.tif *.tiff *.mat);;All files (*)");
    const QString spectrumFilter = tr("Spectra (*.csv *.txt *.json *.sli *.hdr);;All files (*)");

    auto* darkBox = new QGroupBox(tr("Dark reference"), this);
    auto* darkForm = new QFormLayout(darkBox);
    darkEdit_ = new QLineEdit(darkBox);
    darkEdit_->setObjectName("darkEdit");
    darkEdit_->setPlaceholderText(tr("None: no dark subtraction"));
    darkEdit_->setToolTip(
        tr("A dark cube (lens cap, or the camera's dark session): its mean per band is "
           "subtracted"));
    auto* darkBrowse = new QToolButton(darkBox);
    darkBrowse->setText(tr("Browse..."));
    addFormRow(darkForm, tr("&Dark cube:"), fileRow(darkEdit_, darkBrowse), darkEdit_);

    auto* whiteBox = new QGroupBox(tr("White reference cube"), this);
    auto* whiteForm = new QFormLayout(whiteBox);
    whiteEdit_ = new QLineEdit(whiteBox);
    whiteEdit_->setObjectName("whiteEdit");
    whiteEdit_->setPlaceholderText(tr("None: panels in the frames only"));
    whiteEdit_->setToolTip(tr("A cube recorded on a white panel before the flight (the Cubert workflow)"));
    auto* whiteBrowse = new QToolButton(whiteBox);
    whiteBrowse->setText(tr("Browse..."));
    addFormRow(whiteForm, tr("&White cube:"), fileRow(whiteEdit_, whiteBrowse), whiteEdit_);
    whiteExposure_ = new QDoubleSpinBox(whiteBox);
    whiteExposure_->setObjectName("whiteExposureSpin");
    whiteExposure_->setRange(0, 100000);
    whiteExposure_->setDecimals(3);
    whiteExposure_->setSuffix(tr(" ms"));
    whiteExposure_->setSpecialValueText(tr("not known"));
    whiteExposure_->setToolTip(
        tr("The white cube's integration time: frames with other exposures are scaled "
           "by it"));
    whiteForm->addRow(tr("&Exposure:"), whiteExposure_);
    whiteConstant_ = new QRadioButton(tr("Co&nstant"), whiteBox);
    whiteConstant_->setChecked(true);
    whiteReflectance_ = new QDoubleSpinBox(whiteBox);
    whiteReflectance_->setObjectName("whiteReflectanceSpin");
    whiteReflectance_->setRange(0.001, 1.5);
    whiteReflectance_->setDecimals(3);
    whiteReflectance_->setSingleStep(0.01);
    whiteReflectance_->setValue(kDefaultWhiteReflectance);
    whiteSpectrum_ = new QRadioButton(tr("&Spectrum file"), whiteBox);
    whiteSpectrumEdit_ = new QLineEdit(whiteBox);
    whiteSpectrumEdit_->setObjectName("whiteSpectrumEdit");
    whiteSpectrumEdit_->setEnabled(false);
    auto* spectrumBrowse = new QToolButton(whiteBox);
    spectrumBrowse->setText(tr("Browse..."));
    spectrumBrowse->setEnabled(false);
    auto* reflectanceRow = new QHBoxLayout;
    reflectanceRow->addWidget(whiteConstant_);
    reflectanceRow->addWidget(whiteReflectance_);
    reflectanceRow->addSpacing(12);
    reflectanceRow->addWidget(whiteSpectrum_);
    reflectanceRow->addWidget(whiteSpectrumEdit_, 1);
    reflectanceRow->addWidget(spectrumBrowse);
    auto* reflectanceLabel = new QLabel(tr("Panel reflectance:"), whiteBox);
    whiteForm->addRow(reflectanceLabel, reflectanceRow);
    auto* group = new QButtonGroup(this);
    group->addButton(whiteConstant_);
    group->addButton(whiteSpectrum_);
    connect(whiteSpectrum_, &QRadioButton::toggled, this, [this, spectrumBrowse](bool on) {
        whiteSpectrumEdit_->setEnabled(on);
        spectrumBrowse->setEnabled(on);
        whiteReflectance_->setEnabled(!on);
        inputsEdited();
    });

    auto* panelBox = new QGroupBox(tr("Reference panels in the frames"), this);
    auto* panelLayout = new QVBoxLayout(panelBox);
    panels_ = new PanelTable(panelBox);
    drawButton_ = new QPushButton(tr("Draw on &Frame"), panelBox);
    drawButton_->setObjectName("drawPanelButton");
    drawButton_->setToolTip(tr("Drag a rectangle over a panel on the shown frame: it becomes a row"));
    auto* addButton = new QPushButton(tr("&Add"), panelBox);
    auto* removeButton = new QPushButton(tr("&Remove"), panelBox);
    auto* loadButton = new QPushButton(tr("&Load..."), panelBox);
    loadButton->setToolTip(tr("Read the panels from a panels.json file"));
    auto* saveButton = new QPushButton(tr("Sa&ve..."), panelBox);
    saveButton->setToolTip(tr("Write the panels to a panels.json file"));
    auto* panelButtons = new QHBoxLayout;
    for (QPushButton* b : {drawButton_, addButton, removeButton}) panelButtons->addWidget(b);
    panelButtons->addStretch(1);
    panelButtons->addWidget(loadButton);
    panelButtons->addWidget(saveButton);
    panelLayout->addWidget(panels_, 1);
    panelLayout->addLayout(panelButtons);
    auto* panelHint = new QLabel(tr("One panel: a white reference; two or more of different reflectance: the "
                                    "empirical line (least squares per band)."),
                                 panelBox);
    panelHint->setWordWrap(true);
    panelLayout->addWidget(panelHint);

    summary_ = new QLabel(tr("Choose the references, then Compute."), this);
    summary_->setObjectName("calibrationSummary");
    summary_->setWordWrap(true);
    summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    messages_ = new QListWidget(this);
    messages_->setObjectName("calibrationMessages");
    messages_->setWordWrap(true);
    messages_->setMaximumHeight(110);
    messages_->setToolTip(tr("Warnings and errors of the last Compute"));
    plot_ = new CalibrationPlot(this);

    computeButton_ = new QPushButton(tr("C&ompute"), this);
    computeButton_->setObjectName("computeButton");
    applyButton_ = new QPushButton(tr("A&pply"), this);
    applyButton_->setObjectName("applyButton");
    applyButton_->setToolTip(tr("Calibrate the flight with this and save it to the flight file"));
    applyButton_->setEnabled(false);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    buttons->addButton(computeButton_, QDialogButtonBox::ActionRole);
    buttons->addButton(applyButton_, QDialogButtonBox::ApplyRole);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

    auto* left = new QVBoxLayout;
    left->addWidget(darkBox);
    left->addWidget(whiteBox);
    left->addWidget(panelBox, 1);
    auto* right = new QVBoxLayout;
    right->addWidget(summary_);
    right->addWidget(messages_);
    right->addWidget(plot_, 1);
    auto* columns = new QHBoxLayout;
    columns->addLayout(left, 5);
    columns->addLayout(right, 4);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(columns, 1);
    layout->addWidget(buttons);

    connect(darkBrowse, &QToolButton::clicked, this,
            [this, cubeFilter] { browse(darkEdit_, tr("Dark cube"), cubeFilter); });
    connect(whiteBrowse, &QToolButton::clicked, this,
            [this, cubeFilter] { browse(whiteEdit_, tr("White-reference cube"), cubeFilter); });
    connect(spectrumBrowse, &QToolButton::clicked, this, [this, spectrumFilter] {
        browse(whiteSpectrumEdit_, tr("White panel spectrum"), spectrumFilter);
    });
    for (QLineEdit* edit : {darkEdit_, whiteEdit_, whiteSpectrumEdit_})
        connect(edit, &QLineEdit::textChanged, this, &CalibrationDialog::inputsEdited);
    for (QDoubleSpinBox* spin : {whiteExposure_, whiteReflectance_})
        connect(spin, &QDoubleSpinBox::valueChanged, this, &CalibrationDialog::inputsEdited);
    connect(panels_, &PanelTable::panelsChanged, this, [this] {
        inputsEdited();
        emit panelsChanged();
    });
    connect(drawButton_, &QPushButton::clicked, this, &CalibrationDialog::drawPanelRequested);
    connect(addButton, &QPushButton::clicked, this, [this] {
        PanelSpec panel;
        panel.name = panels_->freshName().toStdString();
        panel.frameId = flight_.frames.empty() ? 0 : flight_.frames.front().id;
        panel.rect = PixelRect{0, 0, 10, 10};
        panel.reflectance = whiteReflectance_->value();
        panels_->addPanel(panel);
        panels_->setCurrentCell(panels_->rowCount() - 1, PanelTable::X);
    });
    connect(removeButton, &QPushButton::clicked, this, [this] {
        if (panels_->currentRow() >= 0) {
            panels_->removeRow(panels_->currentRow());
            emit panels_->panelsChanged();
        }
    });
    connect(loadButton, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Load panels"), panelsFile_,
                                                          tr("Panels (*.json);;All files (*)"));
        if (!path.isEmpty()) loadPanels(path);
    });
    connect(saveButton, &QPushButton::clicked, this, [this] {
        const QString suggested =
            panelsFile_.isEmpty()
                ? QString::fromStdString((flight_.file.parent_path() / kPanelsFileName).string())
                : panelsFile_;
        const QString path =
            QFileDialog::getSaveFileName(this, tr("Save panels"), suggested, tr("Panels (*.json)"));
        if (!path.isEmpty()) savePanels(path);
    });
    connect(computeButton_, &QPushButton::clicked, this, &CalibrationDialog::compute);
    connect(applyButton_, &QPushButton::clicked, this, &CalibrationDialog::applyResult);
    if (calibrationInputsFlight(inputs) == QString::fromStdString(flight_.file.string())) restore(inputs);
    resize(1180, 700);
}

CalibrationDialog::~CalibrationDialog() = default;

void CalibrationDialog::browse(QLineEdit* edit, const QString& title, const QString& filter) {
    const QString start =
        edit->text().isEmpty() ? QString::fromStdString(flight_.file.parent_path().string()) : edit->text();
    const QString path = QFileDialog::getOpenFileName(this, title, start, filter);
    if (!path.isEmpty()) edit->setText(path);
}

void CalibrationDialog::restore(const QJsonObject& json) {
    try {
        const CalibrationInputs in = calibrationInputsFromJson(json);
        darkEdit_->setText(QString::fromStdString(in.darkCube.string()));
        whiteEdit_->setText(QString::fromStdString(in.whiteCube.string()));
        whiteExposure_->setValue(in.whiteIntegrationMs.value_or(0.0));
        whiteReflectance_->setValue(in.whiteReflectance);
        whiteSpectrumEdit_->setText(QString::fromStdString(in.whiteReflectanceFile.string()));
        (in.whiteReflectanceFile.empty() ? whiteConstant_ : whiteSpectrum_)->setChecked(true);
        panelsFile_ = QString::fromStdString(in.panels.file.string());
        panels_->setPanels(in.panels);
    } catch (const std::exception& e) {
        addMessage(
            tr("The session's calibration inputs do not read: %1").arg(QString::fromStdString(e.what())),
            true);
    }
}

CalibrationInputs CalibrationDialog::inputs() const {
    CalibrationInputs in;
    in.darkCube = darkEdit_->text().trimmed().toStdString();
    in.whiteCube = whiteEdit_->text().trimmed().toStdString();
    if (whiteExposure_->value() > 0) in.whiteIntegrationMs = whiteExposure_->value();
    in.whiteReflectance = whiteReflectance_->value();
    if (whiteSpectrum_->isChecked()) {
        in.whiteReflectanceFile = whiteSpectrumEdit_->text().trimmed().toStdString();
        if (!in.whiteCube.empty() && in.whiteReflectanceFile.empty())
            throw Error(
                tr("Give the white panel's spectrum file, or choose a constant reflectance").toStdString());
    }
    const std::filesystem::path panelsFile = panelsFile_.isEmpty()
                                                 ? flight_.file.parent_path() / kPanelsFileName
                                                 : std::filesystem::path(panelsFile_.toStdString());
    in.panels = panels_->panels(panelsFile);
    return in;
}

QJsonObject CalibrationDialog::inputsJson() const {
    return calibrationInputsToJson(inputs(), QString::fromStdString(flight_.file.string()));
}

void CalibrationDialog::inputsEdited() {
    if (!result_ || job_->isRunning()) return;
    result_.reset();  // the plot still shows it, but Apply needs a calibration of what the form says
    applyButton_->setEnabled(false);
    summary_->setText(tr("The inputs changed: Compute again to apply them."));
}

void CalibrationDialog::addMessage(const QString& text, bool error) {
    auto* item = new QListWidgetItem(
        style()->standardIcon(error ? QStyle::SP_MessageBoxCritical : QStyle::SP_MessageBoxWarning), text,
        messages_);
    item->setToolTip(text);
}

void CalibrationDialog::showError(const QString& message) {
    addMessage(message, true);
    summary_->setText(tr("No calibration: see the error below."));
    if (errors_) errors_(tr("Cannot compute the calibration"), message);
}

bool CalibrationDialog::compute() {
    messages_->clear();
    result_.reset();
    applyButton_->setEnabled(false);
    CalibrationInputs in;
    try {
        in = inputs();
    } catch (const std::exception& e) {
        showError(QString::fromStdString(e.what()));
        emit computed();
        return false;
    }
    if (sessionFrames_) in.sessionFrames = sessionFrames_();
    summary_->setText(tr("Computing..."));
    computeButton_->setEnabled(false);
    job_->start([flight = flight_, in](JobContext&) { return buildCalibration(flight, in); },
                [this](const CalibrationBuild& build) {
                    computeButton_->setEnabled(true);
                    showBuild(build);
                    emit computed();
                },
                [this](const QString& message) {
                    computeButton_->setEnabled(true);
                    showError(message);
                    emit computed();
                });
    return true;
}

bool CalibrationDialog::isComputing() const {
    return job_->isRunning();
}

bool CalibrationDialog::waitForCompute(int timeoutMs) {
    return job_->waitForIdle(timeoutMs);
}

void CalibrationDialog::showBuild(const CalibrationBuild& build) {
    result_ = build;
    const StoredCalibration& c = build.calibration;
    QStringList lines;
    lines << (c.method == CalibrationMethod::EmpiricalLine
                  ? tr("<b>Empirical line</b> over %n panel(s)", nullptr,
                       static_cast<int>(build.panels.size()))
                  : tr("<b>White reference</b>"));
    for (const PanelReport& p : build.panels) {
        const QString where = p.frameId < 0 ? tr("white-reference cube") : tr("frame %1").arg(p.frameId);
        lines << tr("%1 (%2): %n pixel(s)", nullptr, p.pixels)
                         .arg(QString::fromStdString(p.name).toHtmlEscaped(), where) +
                     (p.saturatedPixels > 0 ? tr(", %n saturated left out", nullptr, p.saturatedPixels)
                                            : QString());
    }
    lines << (c.calibration.referenceIntegrationMs
                  ? tr("Reference exposure %1 ms: frames are scaled by their own")
                        .arg(*c.calibration.referenceIntegrationMs)
                  : tr("No exposure scaling"));
    if (!c.rmsResidual.empty()) {
        const auto worst = std::max_element(c.rmsResidual.begin(), c.rmsResidual.end());
        std::vector<double> sorted = c.rmsResidual;
        std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
        lines << tr("RMS residual: median %1, largest %2 (band %3)")
                     .arg(sorted[sorted.size() / 2], 0, 'g', 3)
                     .arg(*worst, 0, 'g', 3)
                     .arg(worst - c.rmsResidual.begin() + 1);
    }
    summary_->setText(lines.join(QStringLiteral("<br>")));
    for (const std::string& w : build.warnings) addMessage(QString::fromStdString(w), false);
    plot_->setCalibration(c, wavelengthsNm_);
    applyButton_->setEnabled(static_cast<bool>(apply_));
}

bool CalibrationDialog::applyResult() {
    if (!result_ || !apply_) return false;
    if (!apply_(result_->calibration)) return false;
    summary_->setText(summary_->text() + QStringLiteral("<br>") +
                      tr("<b>Applied</b>: saved to %1").arg(fileName(flight_.file).toHtmlEscaped()));
    emit applied();
    return true;
}

void CalibrationDialog::addDrawnPanel(int frameId, const QRect& pixels) {
    PanelSpec panel;
    panel.name = panels_->freshName().toStdString();
    panel.frameId = frameId;
    panel.rect = PixelRect{pixels.x(), pixels.y(), pixels.width(), pixels.height()};
    panel.reflectance = whiteReflectance_->value();
    panels_->addPanel(panel);
    panels_->setCurrentCell(panels_->rowCount() - 1, PanelTable::Reflectance);
}

bool CalibrationDialog::loadPanels(const QString& path) {
    try {
        const PanelsFile file = loadPanelsFile(path.toStdString());
        panelsFile_ = path;
        panels_->setPanels(file);
        return true;
    } catch (const std::exception& e) {
        if (errors_) errors_(tr("Cannot load the panels"), QString::fromStdString(e.what()));
        addMessage(QString::fromStdString(e.what()), true);
        return false;
    }
}

bool CalibrationDialog::savePanels(const QString& path) {
    try {
        savePanelsFile(panels_->panels(path.toStdString()), path.toStdString());
        panelsFile_ = path;
        return true;
    } catch (const std::exception& e) {
        if (errors_) errors_(tr("Cannot save the panels"), QString::fromStdString(e.what()));
        addMessage(QString::fromStdString(e.what()), true);
        return false;
    }
}

std::vector<ImageView::Outline> CalibrationDialog::outlinesOn(int frameId) const {
    return panels_->outlinesOn(frameId);
}

}  // namespace spectramap::gui
