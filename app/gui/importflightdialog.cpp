#include "importflightdialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QRadioButton>
#include <QScrollArea>
#include <QSettings>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include "backgroundjob.h"
#include "flightlog/csvflightlog.h"
#include "formrow.h"
#include "mapcanvas.h"
#include "pipeline/pluginsessionframes.h"
#include "pipeline/sessionimport.h"
#include "plugin/pluginregistry.h"
#include "plugintexts.h"
#include "sessionsourcesettings.h"
#include "sourceoptionsform.h"
#include "util/error.h"
#include "util/utctime.h"

namespace spectramap::gui {

namespace {

constexpr const char* kSettingsGroup = "importFlight";
// The roles of a CSV log's columns (flightlog/flightlogreader.h), in the order the form lists them.
constexpr std::array<const char*, 9> kColumnRoles{"time",   "lat",        "lon",          "alt",        "yaw",
                                                  "height", "gimbal_yaw", "gimbal_pitch", "gimbal_roll"};

QString columnRoleText(const std::string& role) {
    if (role == "time") return ImportFlightDialog::tr("Time (UTC):");
    if (role == "lat") return ImportFlightDialog::tr("Latitude:");
    if (role == "lon") return ImportFlightDialog::tr("Longitude:");
    if (role == "alt") return ImportFlightDialog::tr("Altitude MSL:");
    if (role == "yaw") return ImportFlightDialog::tr("Heading:");
    if (role == "height") return ImportFlightDialog::tr("Height above take-off:");
    if (role == "gimbal_yaw") return ImportFlightDialog::tr("Gimbal heading:");
    if (role == "gimbal_pitch") return ImportFlightDialog::tr("Gimbal pitch:");
    return ImportFlightDialog::tr("Gimbal roll:");
}

QDoubleSpinBox* spin(QWidget* parent, double min, double max, double value, int decimals,
                     const QString& suffix) {
    auto* box = new QDoubleSpinBox(parent);
    box->setRange(min, max);
    box->setDecimals(decimals);
    box->setValue(value);
    box->setSuffix(suffix);
    return box;
}

// A line edit with a Browse button (and a second one, when asked for), as one form row.
QLineEdit* pathRow(QFormLayout* form, const QString& label, QPushButton** browse,
                   QPushButton** secondBrowse = nullptr) {
    auto* edit = new QLineEdit(form->parentWidget());
    edit->setMinimumWidth(280);
    *browse = new QPushButton(ImportFlightDialog::tr("Browse..."), form->parentWidget());
    auto* row = new QHBoxLayout;
    row->addWidget(edit);
    row->addWidget(*browse);
    if (secondBrowse) {
        *secondBrowse = new QPushButton(form->parentWidget());
        row->addWidget(*secondBrowse);
    }
    addFormRow(form, label, row, edit);
    return edit;
}

QString utcText(std::int64_t utcUs) {
    return QString::fromStdString(formatUtcTime(utcUs / 1000));
}

}  // namespace

ImportFlightDialog::ImportFlightDialog(QWidget* parent, std::shared_ptr<const PluginRegistry> registry)
    : QDialog(parent), registry_(registry ? std::move(registry) : std::make_shared<const PluginRegistry>()) {
    setWindowTitle(tr("Import Flight"));
    setObjectName("ImportFlightDialog");
    job_ = new BackgroundJob(this);
    job_->setDetachOnDestroy(true);  // the work owns its copies of the request and the preview

    auto* left = new QWidget(this);
    buildForm(left);

    auto* results = new QGroupBox(tr("Preview"), left);
    auto* resultForm = new QFormLayout;
    const auto value = [results, resultForm](const QString& label, const char* name) {
        auto* text = new QLabel(results);
        text->setObjectName(name);
        text->setWordWrap(true);
        text->setTextInteractionFlags(Qt::TextSelectableByMouse);
        resultForm->addRow(label, text);
        return text;
    };
    logText_ = value(tr("Log:"), "importLog");
    offsetText_ = value(tr("Time offset:"), "importOffset");
    trackText_ = value(tr("Track:"), "importTrack");
    framesText_ = value(tr("Frames:"), "importFrames");
    heightText_ = value(tr("Height above ground:"), "importHeight");
    leftOut_ = new QTableWidget(0, 2, results);
    leftOut_->setObjectName("importLeftOut");
    leftOut_->setHorizontalHeaderLabels({tr("Frame left out"), tr("Reason")});
    leftOut_->horizontalHeader()->setStretchLastSection(true);
    leftOut_->verticalHeader()->hide();
    leftOut_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    leftOut_->setMaximumHeight(84);
    messages_ = new QListWidget(results);
    messages_->setObjectName("importMessages");
    messages_->setMaximumHeight(60);
    messages_->setWordWrap(true);
    status_ = new QLabel(
        tr("Choose the frames (a folder or a camera session file) and the flight log, then Preview."),
        results);
    status_->setObjectName("importStatus");
    status_->setWordWrap(true);
    auto* resultLayout = new QVBoxLayout(results);
    resultLayout->addWidget(status_);
    resultLayout->addLayout(resultForm);
    resultLayout->addWidget(leftOut_);
    resultLayout->addWidget(messages_);

    canvas_ = new MapCanvas(this);
    canvas_->setObjectName("importMapCanvas");
    canvas_->setPlaceholderText(
        tr("Preview shows the log's track and each kept frame's footprint here, before any processing."));
    canvas_->setMinimumSize(420, 300);
    // The inputs and what the preview found on the left, the map of it on the right.
    static_cast<QVBoxLayout*>(left->layout())->addWidget(results);
    auto* splitter = new QSplitter(Qt::Horizontal, this);
    splitter->addWidget(left);
    splitter->addWidget(canvas_);
    splitter->setStretchFactor(1, 1);

    previewButton_ = new QPushButton(tr("&Preview"), this);
    previewButton_->setObjectName("importPreviewButton");
    previewButton_->setDefault(true);
    saveButton_ = new QPushButton(tr("&Save Flight..."), this);
    saveButton_->setObjectName("importSaveButton");
    saveButton_->setToolTip(tr("Write the previewed flight file and open it (then Map > Process Flight)"));
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    buttons->addButton(previewButton_, QDialogButtonBox::ActionRole);
    buttons->addButton(saveButton_, QDialogButtonBox::ActionRole);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(splitter, 1);
    layout->addWidget(buttons);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::close);
    connect(previewButton_, &QPushButton::clicked, this, &ImportFlightDialog::preview);
    connect(saveButton_, &QPushButton::clicked, this, &ImportFlightDialog::saveWithPrompt);
    connect(job_, &BackgroundJob::finished, this, &ImportFlightDialog::updateEnabled);

    restoreSettings();
    updateEnabled();
    resize(1240, 800);
}

ImportFlightDialog::~ImportFlightDialog() = default;

void ImportFlightDialog::buildForm(QWidget* formParent) {
    auto* inputs = new QGroupBox(tr("Inputs"), formParent);
    auto* form = new QFormLayout(inputs);
    QPushButton* browseFrames = nullptr;
    QPushButton* browseSession = nullptr;
    QPushButton* browseLog = nullptr;
    QPushButton* browseDem = nullptr;
    frames_ = pathRow(form, tr("&Frames:"), &browseFrames, &browseSession);
    frames_->setObjectName("importFramesEdit");
    frames_->setPlaceholderText(
        tr("a folder with telemetry.csv, or a session file (%1)").arg(kSessionFileSuffix));
    frames_->setToolTip(
        tr("A folder of cubes with telemetry.csv (the camera's time and, if it has one, its GPS), or a "
           "camera session file (%1: the camera's own record, read through its source plugin; the flight's "
           "frames then name the session's measurements)")
            .arg(kSessionFileSuffix));
    // A browse for each form: a folder dialog cannot pick a file, nor a file dialog a folder.
    browseFrames->setText(tr("Folder..."));
    browseFrames->setToolTip(tr("Choose a frames folder (cubes and telemetry.csv)"));
    browseSession->setText(tr("Session..."));
    browseSession->setObjectName("importBrowseSession");
    browseSession->setToolTip(tr("Choose a camera session file (%1)").arg(kSessionFileSuffix));
    buildSessionBox(inputs);
    form->addRow(sessionBox_);
    log_ = pathRow(form, tr("Flight &log:"), &browseLog);
    log_->setObjectName("importLogEdit");
    log_->setToolTip(
        tr("The drone's log: PX4 ULog (.ulg), ArduPilot DataFlash (.bin) or a CSV flight record"));
    columnsMode_ = new QComboBox(inputs);
    columnsMode_->setObjectName("importColumnsMode");
    columnsMode_->addItem(tr("Detect: PX4 ULog, ArduPilot DataFlash or DJI flight record CSV"));
    columnsMode_->addItem(tr("CSV with the columns below"));
    form->addRow(tr("Log &columns:"), columnsMode_);
    columnsBox_ = new QWidget(inputs);
    auto* grid = new QGridLayout(columnsBox_);
    grid->setContentsMargins(0, 0, 0, 0);
    const LogColumns dji = djiFlightRecordColumns();
    for (std::size_t i = 0; i < kColumnRoles.size(); ++i) {
        const std::string role = kColumnRoles[i];
        auto* edit = new QLineEdit(columnsBox_);
        edit->setObjectName(QString::fromStdString("importColumn_" + role));
        if (const auto it = dji.find(role); it != dji.end())
            edit->setPlaceholderText(QString::fromStdString(it->second));  // the DJI record's name as a hint
        auto* label = new QLabel(columnRoleText(role), columnsBox_);
        label->setBuddy(edit);
        const int row = static_cast<int>(i) / 2, column = static_cast<int>(i) % 2 * 2;
        grid->addWidget(label, row, column);
        grid->addWidget(edit, row, column + 1);
        columns_[role] = edit;
    }
    form->addRow(columnsBox_);
    dem_ = pathRow(form, tr("&DEM (optional):"), &browseDem);
    dem_->setObjectName("importDemEdit");
    dem_->setPlaceholderText(tr("none: flat ground at the take-off elevation"));
    dem_->setToolTip(
        tr("The terrain (DEM/DSM, any GDAL raster in any CRS): heights above ground from the "
           "log's altitude minus the terrain, and footprints on it"));

    estimate_ = new QRadioButton(tr("&Estimate from the camera's GPS within"), inputs);
    estimate_->setObjectName("importEstimateOffset");
    estimate_->setChecked(true);
    search_ = spin(inputs, 0.1, 86400, 30, 1, tr(" s"));
    search_->setPrefix(tr("± "));
    search_->setObjectName("importSearchSpin");
    given_ = new QRadioButton(tr("G&iven:"), inputs);
    given_->setObjectName("importGivenOffset");
    offset_ = spin(inputs, -1e6, 1e6, 0, 3, tr(" s"));
    offset_->setObjectName("importOffsetSpin");
    offset_->setToolTip(tr("Camera clock + offset = GPS time"));
    auto* offsetRow = new QGridLayout;
    offsetRow->addWidget(estimate_, 0, 0);
    offsetRow->addWidget(search_, 0, 1);
    offsetRow->addWidget(given_, 1, 0);
    offsetRow->addWidget(offset_, 1, 1);
    addFormRow(form, tr("Clock &offset:"), offsetRow, estimate_);
    maxGap_ = spin(inputs, 0.01, 3600, 1, 2, tr(" s"));
    maxGap_->setObjectName("importMaxGapSpin");
    maxGap_->setToolTip(tr("A frame in a longer gap of the log is left out"));
    form->addRow(tr("Longest log &gap:"), maxGap_);
    auto* boresightRow = new QHBoxLayout;
    const std::array<QString, 3> axes{tr("yaw "), tr("pitch "), tr("roll ")};
    for (int i = 0; i < 3; ++i) {
        boresight_[i] = spin(inputs, -360, 360, 0, 2, tr(" °"));
        boresight_[i]->setPrefix(axes[i]);
        boresightRow->addWidget(boresight_[i]);
    }
    boresight_[0]->setObjectName("importBoresightYaw");
    boresight_[1]->setObjectName("importBoresightPitch");
    boresight_[2]->setObjectName("importBoresightRoll");
    addFormRow(form, tr("&Boresight:"), boresightRow, boresight_[0]);
    gimbal_ = new QCheckBox(tr("Use the log's gimbal angles"), inputs);
    gimbal_->setObjectName("importGimbalCheck");
    gimbal_->setChecked(true);
    form->addRow(QString(), gimbal_);
    fovGiven_ = new QCheckBox(tr("For frames without fov_deg:"), inputs);
    fovGiven_->setObjectName("importFovCheck");
    fov_ = spin(inputs, 0.1, 179.9, 35, 2, tr(" °"));
    fov_->setObjectName("importFovSpin");
    auto* fovRow = new QHBoxLayout;
    fovRow->addWidget(fovGiven_);
    fovRow->addWidget(fov_);
    addFormRow(form, tr("Field of &view:"), fovRow, fovGiven_);
    strict_ = new QCheckBox(tr("Strict: a frame the log does not cover is an error"), inputs);
    strict_->setObjectName("importStrictCheck");
    form->addRow(QString(), strict_);

    // The inputs scroll when the named CSV columns make them taller than the window.
    auto* scroll = new QScrollArea(formParent);
    scroll->setWidget(inputs);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setMinimumWidth(inputs->sizeHint().width() + 20);
    auto* layout = new QVBoxLayout(formParent);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(scroll, 1);

    connect(browseFrames, &QPushButton::clicked, this, [this] {
        const QString dir = QFileDialog::getExistingDirectory(this, tr("Frames folder"), frames_->text());
        if (!dir.isEmpty()) frames_->setText(dir);
    });
    connect(browseSession, &QPushButton::clicked, this, [this] {
        browseFile(frames_, tr("Camera session"),
                   tr("Camera sessions (*%1);;All files (*)").arg(kSessionFileSuffix));
    });
    connect(browseLog, &QPushButton::clicked, this, [this] {
        browseFile(log_, tr("Flight log"), tr("Flight logs (*.ulg *.bin *.csv);;All files (*)"));
    });
    connect(browseDem, &QPushButton::clicked, this, [this] {
        browseFile(dem_, tr("DEM"), tr("Rasters (*.tif *.tiff *.img *.vrt *.asc);;All files (*)"));
    });
    for (QLineEdit* edit : {frames_, log_, dem_})
        connect(edit, &QLineEdit::textChanged, this, &ImportFlightDialog::inputsEdited);
    for (const auto& entry : columns_)
        connect(entry.second, &QLineEdit::textChanged, this, &ImportFlightDialog::inputsEdited);
    connect(columnsMode_, &QComboBox::currentIndexChanged, this, &ImportFlightDialog::inputsEdited);
    connect(sessionForm_, &SourceOptionsForm::edited, this, &ImportFlightDialog::inputsEdited);
    for (QDoubleSpinBox* box : {search_, offset_, maxGap_, fov_, boresight_[0], boresight_[1], boresight_[2]})
        connect(box, &QDoubleSpinBox::valueChanged, this, &ImportFlightDialog::inputsEdited);
    for (QAbstractButton* button :
         std::initializer_list<QAbstractButton*>{estimate_, given_, gimbal_, fovGiven_, strict_})
        connect(button, &QAbstractButton::toggled, this, &ImportFlightDialog::inputsEdited);
}

// The session plugin's settings, a field per option it declares; or, without the plugin, why a session
// cannot be read.
void ImportFlightDialog::buildSessionBox(QWidget* parent) {
    const bool loaded = registry_->isLoaded(kSessionSourcePluginId);
    auto* box = new QGroupBox(
        loaded ? tr("Session settings (%1)").arg(pluginName(registry_->loadedRecord(kSessionSourcePluginId)))
               : tr("Session settings"),
        parent);
    box->setObjectName("importSessionBox");
    sessionHint_ = new QLabel(box);
    sessionHint_->setObjectName("importSessionHint");
    sessionHint_->setWordWrap(true);
    sessionHint_->setText(
        loaded ? tr("The source plugin %1 reads the session with these settings; processing the flight uses "
                    "the same.")
                     .arg(kSessionSourcePluginId)
               : tr("The source plugin %1 that reads camera sessions is not loaded (Help > About Plugins): "
                    "a session cannot be imported without it.")
                     .arg(kSessionSourcePluginId));
    sessionForm_ = new SourceOptionsForm(box);
    if (loaded) sessionForm_->setDeclaration(sessionSourceOptions(*registry_));
    auto* layout = new QVBoxLayout(box);
    layout->addWidget(sessionHint_);
    layout->addWidget(sessionForm_);
    sessionBox_ = box;
}

bool ImportFlightDialog::framesAreSession() const {
    return framesInputKind(frames_->text().trimmed().toStdString()) == FramesInputKind::Session;
}

void ImportFlightDialog::browseFile(QLineEdit* edit, const QString& title, const QString& filter) {
    const QString start = edit->text().isEmpty() ? frames_->text() : edit->text();
    const QString path = QFileDialog::getOpenFileName(this, title, start, filter);
    if (!path.isEmpty()) edit->setText(path);
}

QLineEdit* ImportFlightDialog::logColumnEdit(const std::string& role) const {
    const auto it = columns_.find(role);
    return it == columns_.end() ? nullptr : it->second;
}

ImportFlightRequest ImportFlightDialog::request() const {
    ImportFlightRequest request;
    const QString frames = frames_->text().trimmed();
    const QString log = log_->text().trimmed();
    if (frames.isEmpty())
        throw Error(tr("Choose the frames: a folder (the cubes and telemetry.csv) or a camera session file "
                       "(%1).")
                        .arg(kSessionFileSuffix)
                        .toStdString());
    if (log.isEmpty()) throw Error(tr("Choose the drone's flight log.").toStdString());
    request.frames = QFileInfo(frames).absoluteFilePath().toStdString();
    if (framesAreSession()) request.sessionOptions = sessionForm_->values();
    request.logPath = QFileInfo(log).absoluteFilePath().toStdString();
    FlightImportOptions& options = request.options;
    if (columnsMode_->currentIndex() == 1) {
        for (const auto& [role, edit] : columns_)
            if (!edit->text().trimmed().isEmpty())
                options.log.columns[role] = edit->text().trimmed().toStdString();
        for (const char* role : {"time", "lat", "lon"})
            if (!options.log.columns.count(role))
                throw Error(tr("Name the CSV log's time, latitude and longitude columns (or let the "
                               "log's format be detected).")
                                .toStdString());
    }
    if (given_->isChecked()) options.timeOffsetS = offset_->value();
    options.timeOffsetSearchS = search_->value();
    options.maxGapS = maxGap_->value();
    options.strict = strict_->isChecked();
    options.mounting.boresightYawDeg = boresight_[0]->value();
    options.mounting.boresightPitchDeg = boresight_[1]->value();
    options.mounting.boresightRollDeg = boresight_[2]->value();
    options.mounting.useGimbal = gimbal_->isChecked();
    if (fovGiven_->isChecked()) options.fovDeg = fov_->value();
    if (!dem_->text().trimmed().isEmpty())
        options.demPath = QFileInfo(dem_->text().trimmed()).absoluteFilePath().toStdString();
    // Where the CLI writes by default; Save Flight... elsewhere imports again for that file.
    options.flightFile = framesFolder(request.frames) / kFlightFileName;
    return request;
}

bool ImportFlightDialog::preview() {
    ImportFlightRequest request;
    try {
        request = this->request();
    } catch (const std::exception& e) {
        showError(tr("Cannot import the flight"), QString::fromStdString(e.what()));
        emit previewed();
        return false;
    }
    rememberSettings();
    status_->setText(tr("Importing..."));
    job_->start(
        [registry = registry_, request](JobContext&) { return previewFlightImport(*registry, request); },
        [this](ImportFlightPreview preview) {
            showPreview(std::move(preview));
            emit previewed();
        },
        [this](const QString& message) {
            showError(tr("Cannot import the flight"), message);
            emit previewed();
        });
    updateEnabled();
    return true;
}

void ImportFlightDialog::showPreview(ImportFlightPreview preview) {
    const FlightImport& import = preview.import;
    logText_->setText(tr("%1 (%2)").arg(QString::fromStdString(import.logFormat),
                                        QString::fromStdString(preview.request.logPath.filename().string())));
    const TimeOffsetEstimate& offset = import.timeOffset;
    offsetText_->setText(
        offset.estimated ? tr("%1 s, estimated from %2 of %3 camera GPS fixes (± %4 s, residual RMS %5 m)")
                               .arg(offset.offsetS, 0, 'f', 3)
                               .arg(offset.fixesUsed)
                               .arg(offset.fixesGiven)
                               .arg(offset.uncertaintyS, 0, 'f', 3)
                               .arg(offset.residualRmsM, 0, 'f', 2)
                         : tr("%1 s, given").arg(offset.offsetS, 0, 'f', 3));
    trackText_->setText(tr("%1 to %2 (%3 s), %4 m long, %n position(s)", nullptr,
                           static_cast<int>(import.trackPositions.size()))
                            .arg(utcText(import.trackStartUtcUs), utcText(import.trackEndUtcUs))
                            .arg(double(import.trackEndUtcUs - import.trackStartUtcUs) / 1e6, 0, 'f', 1)
                            .arg(import.trackLengthM, 0, 'f', 1));
    const int kept = static_cast<int>(import.flight.frames.size());
    const int leftOut = static_cast<int>(import.poses.leftOut.size());
    framesText_->setText(tr("%n kept", nullptr, kept) + ", " + tr("%n left out", nullptr, leftOut));
    heightText_->setText(
        import.flight.dem.empty()
            ? tr("flat ground at the take-off elevation (no DEM)")
            : tr("the DEM %1: the log's altitude minus the terrain under the camera")
                  .arg(QString::fromStdString(preview.request.options.demPath.filename().string())));
    leftOut_->setRowCount(leftOut);
    for (int row = 0; row < leftOut; ++row) {
        const LeftOutFrame& frame = import.poses.leftOut[row];
        leftOut_->setItem(row, 0, new QTableWidgetItem(QString::fromStdString(frame.id)));
        leftOut_->setItem(row, 1, new QTableWidgetItem(QString::fromStdString(frame.reason)));
    }
    leftOut_->resizeColumnToContents(0);
    messages_->clear();
    for (const std::string& warning : import.warnings)
        messages_->addItem(tr("Warning: %1").arg(QString::fromStdString(warning)));
    for (const std::string& note : import.poses.notes)
        messages_->addItem(tr("Note: %1").arg(QString::fromStdString(note)));
    for (const std::string& problem : preview.notDrawn)
        messages_->addItem(tr("Footprint not drawn: %1").arg(QString::fromStdString(problem)));
    if (messages_->count() == 0) messages_->addItem(tr("No warnings from the log or the track."));
    canvas_->clear();  // follow (zoom to) the new preview
    canvas_->setScene(preview.scene);
    preview_ = std::move(preview);
    stale_ = false;
    status_->setText(
        tr("Preview of the import: Save Flight... writes it and opens it for Map > Process Flight."));
    updateEnabled();
}

void ImportFlightDialog::showError(const QString& title, const QString& message) {
    preview_.reset();
    stale_ = false;
    canvas_->clear();
    leftOut_->setRowCount(0);
    messages_->clear();
    for (QLabel* label : {logText_, offsetText_, trackText_, framesText_, heightText_}) label->clear();
    status_->setText(message);
    updateEnabled();
    if (errors_) errors_(title, message);
}

bool ImportFlightDialog::saveWithPrompt() {
    if (!isPreviewCurrent()) return false;
    QSettings settings;
    const QString dir = settings.value(QString(kSettingsGroup) + "/saveDir").toString();
    const QString suggested = dir.isEmpty()
                                  ? QString::fromStdString(preview_->request.options.flightFile.string())
                                  : QDir(dir).filePath(QString(kFlightFileName));
    const QString path =
        savePrompt_ ? savePrompt_(suggested)
                    : QFileDialog::getSaveFileName(this, tr("Save flight"), suggested, tr("Flight (*.json)"));
    return !path.isEmpty() && save(path);
}

bool ImportFlightDialog::save(const QString& path) {
    if (!isPreviewCurrent() || job_->isRunning()) return false;
    const QString file = QFileInfo(path).absoluteFilePath();
    status_->setText(tr("Saving %1...").arg(file));
    job_->start(
        [registry = registry_, preview = *preview_, file](JobContext&) {
            saveImportedFlight(*registry, preview, file.toStdString());
            return file;
        },
        [this](const QString& written) {
            QSettings().setValue(QString(kSettingsGroup) + "/saveDir", QFileInfo(written).absolutePath());
            status_->setText(tr("Saved %1").arg(written));
            emit saved(written);
        },
        [this](const QString& message) {
            status_->setText(message);
            if (errors_) errors_(tr("Cannot save the flight"), message);
        });
    updateEnabled();
    return true;
}

bool ImportFlightDialog::isBusy() const {
    return job_->isRunning();
}

bool ImportFlightDialog::waitForIdle(int timeoutMs) {
    return job_->waitForIdle(timeoutMs);
}

void ImportFlightDialog::inputsEdited() {
    columnsBox_->setVisible(columnsMode_->currentIndex() == 1);
    columnsBox_->setEnabled(columnsMode_->currentIndex() == 1);
    search_->setEnabled(estimate_->isChecked());
    offset_->setEnabled(given_->isChecked());
    fov_->setEnabled(fovGiven_->isChecked());
    sessionBox_->setVisible(framesAreSession());
    if (preview_ && !stale_) {
        stale_ = true;
        status_->setText(tr("The inputs changed since the preview: Preview again before saving."));
    }
    updateEnabled();
}

void ImportFlightDialog::updateEnabled() {
    previewButton_->setEnabled(!job_->isRunning());
    saveButton_->setEnabled(!job_->isRunning() && isPreviewCurrent());
}

void ImportFlightDialog::restoreSettings() {
    QSettings settings;
    settings.beginGroup(kSettingsGroup);
    frames_->setText(settings.value("framesDir").toString());
    log_->setText(settings.value("log").toString());
    dem_->setText(settings.value("dem").toString());
    columnsMode_->setCurrentIndex(settings.value("columnsMode", 0).toInt() == 1 ? 1 : 0);
    for (const auto& [role, edit] : columns_)
        edit->setText(settings.value(QString::fromStdString("column/" + role)).toString());
    (settings.value("offsetGiven", false).toBool() ? given_ : estimate_)->setChecked(true);
    offset_->setValue(settings.value("offsetS", 0.0).toDouble());
    search_->setValue(settings.value("searchS", 30.0).toDouble());
    maxGap_->setValue(settings.value("maxGapS", 1.0).toDouble());
    const QVariantList boresight = settings.value("boresightDeg").toList();
    for (int i = 0; i < 3; ++i)
        boresight_[i]->setValue(boresight.size() == 3 ? boresight[i].toDouble() : 0.0);
    gimbal_->setChecked(settings.value("useGimbal", true).toBool());
    fovGiven_->setChecked(settings.value("fovGiven", false).toBool());
    fov_->setValue(settings.value("fovDeg", 35.0).toDouble());
    strict_->setChecked(settings.value("strict", false).toBool());
    sessionForm_->setValues(rememberedSessionSourceOptions(*registry_));
    inputsEdited();
}

void ImportFlightDialog::rememberSettings() const {
    QSettings settings;
    settings.beginGroup(kSettingsGroup);
    settings.setValue("framesDir", frames_->text().trimmed());
    settings.setValue("log", log_->text().trimmed());
    settings.setValue("dem", dem_->text().trimmed());
    settings.setValue("columnsMode", columnsMode_->currentIndex());
    for (const auto& [role, edit] : columns_)
        settings.setValue(QString::fromStdString("column/" + role), edit->text().trimmed());
    settings.setValue("offsetGiven", given_->isChecked());
    settings.setValue("offsetS", offset_->value());
    settings.setValue("searchS", search_->value());
    settings.setValue("maxGapS", maxGap_->value());
    settings.setValue("boresightDeg",
                      QVariantList{boresight_[0]->value(), boresight_[1]->value(), boresight_[2]->value()});
    settings.setValue("useGimbal", gimbal_->isChecked());
    settings.setValue("fovGiven", fovGiven_->isChecked());
    settings.setValue("fovDeg", fov_->value());
    settings.setValue("strict", strict_->isChecked());
    // What processing reads the flight's session frames with; a form without the plugin has nothing to keep.
    if (framesAreSession() && sessionForm_->rowCount() > 0)
        rememberSessionSourceOptions(sessionForm_->values());
}

}  // namespace spectramap::gui
