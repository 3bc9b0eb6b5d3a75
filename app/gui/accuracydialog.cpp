#include "accuracydialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <cmath>

#include "accuracywidgets.h"
#include "classificationpanel.h"
#include "confusionheatmap.h"
#include "evaluate/accuracycsv.h"
#include "mapaccuracypanel.h"
#include "plugin/pluginregistry.h"
#include "plugintexts.h"
#include "sweepplot.h"
#include "util/error.h"
#include "util/feedback.h"

namespace spectramap::gui {

namespace {
constexpr int kSweepPointsByDefault = 50;
constexpr double kMaxSweepPoints = 10000;
constexpr const char* kTruthKey = "accuracy/truthPath";
constexpr const char* kMappingKey = "accuracy/classMapping";  // truth path -> {truth value: class name}
constexpr int kNotChosen = -1;

// (to - from) / n rounded to 1, 2 or 5 times a power of ten, so the sweep's thresholds read well.
double niceStep(double span, int n) {
    if (!(span > 0)) return 1.0;
    const double raw = span / n;
    const double power = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0})
        if (raw <= m * power * 1.0000001) return m * power;
    return 10.0 * power;
}

}  // namespace

AccuracyDialog::AccuracyDialog(std::shared_ptr<const Cube> cube, SpectralLibrary library,
                               std::shared_ptr<const PluginRegistry> registry, std::string classifierId,
                               double threshold, ThresholdInfo info, QWidget* parent)
    : QDialog(parent),
      cube_(std::move(cube)),
      library_(std::move(library)),
      registry_(std::move(registry)),
      classifierId_(std::move(classifierId)),
      threshold_(threshold),
      figuresThreshold_(threshold),
      info_(std::move(info)) {
    setWindowTitle(tr("Accuracy Assessment"));
    setObjectName("AccuracyDialog");
    job_ = new BackgroundJob(this);
    job_->setDetachOnDestroy(true);  // the run holds its own cube, library and registry
    const QString unit = QString::fromStdString(info_.displayUnit);
    const QString suffix = unit.isEmpty() ? QString() : QStringLiteral(" ") + unit;

    // Inputs.
    truthEdit_ = new QLineEdit(QSettings().value(kTruthKey).toString());
    truthEdit_->setObjectName("truthPath");
    truthEdit_->setPlaceholderText(tr("Label raster of the cube's size (0 = unlabelled)"));
    QHBoxLayout* truthRow = truthPathRow(truthEdit_, tr("Truth raster"));

    referencesCombo_ = new QComboBox;
    referencesCombo_->setObjectName("references");
    referencesCombo_->addItem(
        tr("Current library (%n class(es))", nullptr, static_cast<int>(library_.size())),
        static_cast<int>(AccuracyReferences::Library));
    referencesCombo_->addItem(tr("Class means from the truth"),
                              static_cast<int>(AccuracyReferences::ClassMeans));
    if (library_.empty()) referencesCombo_->setCurrentIndex(1);

    // For a truth without class names: which library class each truth value is, chosen by the user.
    mappingTable_ = new QTableWidget(0, 2);
    mappingTable_->setObjectName("classMapping");
    mappingTable_->setHorizontalHeaderLabels({tr("Truth value"), tr("Library class")});
    mappingTable_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::Stretch);
    mappingTable_->verticalHeader()->setVisible(false);
    mappingTable_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    auto* mappingNote = new QLabel(
        tr("The truth raster has no class names, and its values need not be the library's class ids: choose "
           "the library class of each truth value (or \"none\": its pixels count as errors)."));
    mappingNote->setWordWrap(true);
    mappingBox_ = new QGroupBox(tr("Class mapping"));
    mappingBox_->setObjectName("classMappingBox");
    auto* mappingLayout = new QVBoxLayout(mappingBox_);
    mappingLayout->addWidget(mappingNote);
    mappingLayout->addWidget(mappingTable_);
    mappingBox_->setVisible(false);
    connect(truthEdit_, &QLineEdit::textChanged, this, &AccuracyDialog::updateClassMappingVisibility);
    connect(referencesCombo_, &QComboBox::currentIndexChanged, this,
            &AccuracyDialog::updateClassMappingVisibility);

    const double lo = info_.toDisplay(info_.min), hi = info_.toDisplay(info_.max);
    const auto makeSpin = [&](const QString& name, double value) {
        auto* spin = new QDoubleSpinBox;
        spin->setObjectName(name);
        spin->setDecimals(3);
        spin->setRange(0.0, std::max(hi, 1.0) * 10.0);
        spin->setSuffix(suffix);
        spin->setValue(value);
        return spin;
    };
    fromSpin_ = makeSpin("sweepFrom", lo);
    toSpin_ = makeSpin("sweepTo", hi);
    stepSpin_ = makeSpin("sweepStep", niceStep(hi - lo, kSweepPointsByDefault));
    stepSpin_->setMinimum(0.001);
    auto* sweepRow = new QHBoxLayout;
    for (auto [text, spin] :
         {std::pair{tr("from"), fromSpin_}, {tr("to"), toSpin_}, {tr("step"), stepSpin_}}) {
        sweepRow->addWidget(new QLabel(text));
        sweepRow->addWidget(spin);
    }
    sweepRow->addStretch();

    QString classifierName = QString::fromStdString(classifierId_);
    if (registry_ && registry_->isLoaded(classifierId_))
        classifierName = pluginName(registry_->loadedRecord(classifierId_));
    auto* classifierLabel = new QLabel(tr("%1, threshold %2").arg(classifierName, displayText(threshold_)));
    classifierLabel->setObjectName("classifierLabel");

    auto* form = new QFormLayout;
    auto* truthLabel = new QLabel(tr("&Truth raster:"));
    truthLabel->setBuddy(truthEdit_);
    auto* referencesLabel = new QLabel(tr("&References:"));
    referencesLabel->setBuddy(referencesCombo_);
    form->addRow(truthLabel, truthRow);
    form->addRow(referencesLabel, referencesCombo_);
    form->addRow(tr("Classifier:"), classifierLabel);
    form->addRow(tr("Threshold sweep:"), sweepRow);
    auto* inputs = new QGroupBox(tr("Evaluation"));
    inputs->setLayout(form);

    const RunRow run = makeRunRow(tr("&Evaluate"));
    evaluateButton_ = run.evaluate;
    evaluateButton_->setDefault(true);
    cancelButton_ = run.cancel;
    progress_ = run.progress;
    message_ = run.message;
    QHBoxLayout* runRow = run.layout;
    connect(evaluateButton_, &QPushButton::clicked, this, &AccuracyDialog::evaluate);
    connect(cancelButton_, &QPushButton::clicked, this, &AccuracyDialog::cancel);

    // Results: heat map | figures and per-class table; the sweep below.
    heatMap_ = new ConfusionHeatMap;
    heatMap_->setObjectName("confusionHeatMap");
    auto* matrixBox = new QGroupBox(tr("Confusion matrix (pixels)"));
    auto* matrixLayout = new QVBoxLayout(matrixBox);
    matrixLayout->addWidget(heatMap_);

    oaLabel_ = makeFigureLabel("overallAccuracy");
    kappaLabel_ = makeFigureLabel("kappa");
    iouLabel_ = makeFigureLabel("meanIou");
    unknownLabel_ = makeFigureLabel("unknownFraction");
    QGridLayout* figures = figureRow({{tr("Overall accuracy"), oaLabel_},
                                      {tr("Kappa"), kappaLabel_},
                                      {tr("Mean IoU"), iouLabel_},
                                      {tr("Unknown"), unknownLabel_}});
    figuresAtLabel_ = new QLabel;
    figuresAtLabel_->setObjectName("figuresAt");
    matchedByLabel_ = new QLabel;
    matchedByLabel_->setObjectName("matchedBy");
    matchedByLabel_->setWordWrap(true);
    table_ = makeFiguresTable("perClassTable", {tr("Class"), tr("Producer's"), tr("User's"), tr("F1"),
                                                tr("IoU"), tr("Truth pixels")});
    exportButton_ = makeExportButton("exportCsv", tr("Export accuracy figures"),
                                     [this](const QString& path) { exportCsv(path); });
    auto* figuresBox = new QGroupBox(tr("Figures"));
    auto* figuresLayout = new QVBoxLayout(figuresBox);
    figuresLayout->addLayout(figures);
    figuresLayout->addWidget(figuresAtLabel_);
    figuresLayout->addWidget(matchedByLabel_);
    figuresLayout->addWidget(table_, 1);
    auto* exportRow = new QHBoxLayout;
    exportRow->addStretch();
    exportRow->addWidget(exportButton_);
    figuresLayout->addLayout(exportRow);

    plot_ = new SweepPlot;
    plot_->setObjectName("sweepPlot");
    plot_->setMarker(info_.toDisplay(threshold_));
    useThresholdButton_ = new QPushButton(tr("&Use This Threshold"));
    useThresholdButton_->setObjectName("useThreshold");
    useThresholdButton_->setToolTip(
        tr("Set the classification panel's threshold to the one chosen on the plot"));
    useThresholdButton_->setEnabled(false);
    connect(plot_, &SweepPlot::thresholdClicked, this, &AccuracyDialog::chooseDisplayThreshold);
    connect(useThresholdButton_, &QPushButton::clicked, this,
            [this] { emit thresholdChosen(figuresThreshold_); });
    auto* sweepBox = new QGroupBox(tr("Threshold sweep (click to choose a threshold)"));
    auto* sweepLayout = new QVBoxLayout(sweepBox);
    sweepLayout->addWidget(plot_, 1);
    auto* useRow = new QHBoxLayout;
    useRow->addStretch();
    useRow->addWidget(useThresholdButton_);
    sweepLayout->addLayout(useRow);

    auto* top = new QSplitter(Qt::Horizontal);
    top->addWidget(matrixBox);
    top->addWidget(figuresBox);
    top->setStretchFactor(0, 3);
    top->setStretchFactor(1, 2);
    auto* results = new QSplitter(Qt::Vertical);
    results->addWidget(top);
    results->addWidget(sweepBox);
    results->setStretchFactor(0, 3);
    results->setStretchFactor(1, 2);
    results->setSizes({560, 250});  // the matrix needs the height; the sweep reads well when flatter

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
    connect(buttons, &QDialogButtonBox::rejected, this, &AccuracyDialog::reject);

    auto* frameTab = new QWidget;
    auto* frameLayout = new QVBoxLayout(frameTab);
    frameLayout->addWidget(inputs);
    frameLayout->addWidget(mappingBox_);
    frameLayout->addLayout(runRow);
    frameLayout->addWidget(results, 1);
    mapPanel_ = new MapAccuracyPanel;
    tabs_ = new QTabWidget;
    tabs_->setObjectName("accuracyTabs");
    tabs_->addTab(frameTab, tr("&Frame"));
    tabs_->addTab(mapPanel_, tr("&Map"));

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(tabs_, 1);
    layout->addWidget(buttons);
    resize(1280, 860);
}

AccuracyDialog::~AccuracyDialog() = default;  // job_ cancels the run and lets it end on its own

QString AccuracyDialog::displayText(double natural) const {
    const QString unit = QString::fromStdString(info_.displayUnit);
    const QString value = QString::number(info_.toDisplay(natural), 'g', 4);
    return unit.isEmpty() ? value : tr("%1 %2").arg(value, unit);
}

void AccuracyDialog::evaluate() {
    cancel();  // a newer request replaces a running one
    const std::vector<double> thresholds =
        sweepThresholds(info_.fromDisplay(fromSpin_->value()), info_.fromDisplay(toSpin_->value()),
                        info_.fromDisplay(stepSpin_->value()));
    if (thresholds.empty()) {
        showError(tr("The sweep needs FROM <= TO and a positive STEP."));
        return;
    }
    if (thresholds.size() > kMaxSweepPoints) {
        showError(tr("The sweep would have %1 thresholds; choose a larger step (at most %2).")
                      .arg(thresholds.size())
                      .arg(kMaxSweepPoints));
        return;
    }
    auto request = std::make_shared<AccuracyRequest>();
    request->cube = cube_;
    request->library = library_;
    request->references = static_cast<AccuracyReferences>(referencesCombo_->currentData().toInt());
    request->classifierId = classifierId_;
    request->truthPath = truthEdit_->text().trimmed();
    request->sweepThresholds = thresholds;
    if (classMappingInUse()) {
        bool complete = false;
        request->libraryClassOfTruth = chosenClassMapping(complete);
        if (!complete) {
            showError(tr("Choose the library class of every truth value in the class mapping table."));
            return;
        }
        // Remembered by class name for this truth file: ids change as the library is edited.
        QVariantMap names;
        for (const auto& [value, id] : *request->libraryClassOfTruth) {
            const SpectralClass* c = library_.findById(id);
            names[QString::number(value)] = c ? QString::fromStdString(c->name) : QString();
        }
        QVariantMap remembered = QSettings().value(kMappingKey).toMap();
        remembered[request->truthPath] = names;
        QSettings().setValue(kMappingKey, remembered);
    }
    if (!request->truthPath.isEmpty()) QSettings().setValue(kTruthKey, request->truthPath);
    evaluatedTruth_ = request->truthPath;
    std::shared_ptr<const PluginRegistry> registry = registry_;
    setBusy(true);
    message_->setText(tr("Classifying and evaluating..."));
    job_->start([registry, request](
                    JobContext& context) { return runAccuracy(*registry, *request, &context.feedback()); },
                [this](AccuracyOutcome outcome) { onDone(std::move(outcome)); });
}

void AccuracyDialog::cancel() {
    if (!job_->isRunning()) return;
    job_->drop();  // forget the run without waiting: its result is dropped when it ends
    setBusy(false);
    message_->setText(tr("Canceled."));
    emit evaluationFinished(false);
}

void AccuracyDialog::reject() {
    cancel();
    mapPanel_->cancel();
    QDialog::reject();
}

void AccuracyDialog::onDone(AccuracyOutcome outcome) {
    setBusy(false);
    if (outcome.needsClassMapping) {
        showClassMapping(outcome.truthClasses, evaluatedTruth_);
        showError(outcome.error, false);  // the table is the answer, not a warning box
        message_->setStyleSheet({});      // and a request, not an error
        emit evaluationFinished(false);
        return;
    }
    if (outcome.mapLevelTruth) {
        showError(outcome.error, false);
        mapPanel_->offerTruth(evaluatedTruth_);
        showMapTab();
        emit evaluationFinished(false);
        return;
    }
    if (!outcome.ok()) {
        showError(outcome.error);
        emit evaluationFinished(false);
        return;
    }
    outcome_ = std::move(outcome);
    figuresThreshold_ = threshold_;
    plot_->setSweep(outcome_->sweep, info_);
    plot_->setMarker(info_.toDisplay(figuresThreshold_));
    showFigures();
    QString text = tr("Evaluated %n labelled pixel(s).", nullptr, static_cast<int>(shownMatrix_->total()));
    if (!outcome_->unmatchedTruth.empty()) {
        QStringList names;
        for (const std::string& name : outcome_->unmatchedTruth) names << QString::fromStdString(name);
        text +=
            QStringLiteral(" ") + tr("No reference for the truth class(es) %1: their pixels count as errors.")
                                      .arg(names.join(", "));
    }
    message_->setStyleSheet({});
    message_->setText(text);
    switch (outcome_->matchedBy) {
        case MatchedBy::Name:
            matchedByLabel_->setText(
                tr("Classes matched by name (library class = truth class of that name)."));
            break;
        case MatchedBy::Hand:
            matchedByLabel_->setText(tr("Classes matched by hand (the class mapping table)."));
            break;
        case MatchedBy::TruthItself:
            matchedByLabel_->setText(tr("References made from the truth's own classes."));
            break;
        case MatchedBy::Id:
            matchedByLabel_->setText(tr("Classes matched by id: neither side has class names."));
            break;
    }
    exportButton_->setEnabled(true);
    useThresholdButton_->setEnabled(true);
    lastError_.clear();
    emit evaluationFinished(true);
}

void AccuracyDialog::chooseDisplayThreshold(double displayValue) {
    if (!outcome_) return;
    figuresThreshold_ = info_.fromDisplay(std::max(displayValue, 0.0));
    plot_->setMarker(info_.toDisplay(figuresThreshold_));
    showFigures();
}

void AccuracyDialog::showFigures() {
    shownMatrix_ = outcome_->matrixAt(figuresThreshold_);
    const ConfusionMatrix& m = *shownMatrix_;
    heatMap_->setMatrix(m);
    oaLabel_->setText(figureText(m.overallAccuracy()));
    kappaLabel_->setText(figureText(m.kappa()));
    iouLabel_->setText(figureText(m.meanIou()));
    unknownLabel_->setText(std::isnan(m.unknownFraction())
                               ? QStringLiteral("–")
                               : QStringLiteral("%1 %").arg(100.0 * m.unknownFraction(), 0, 'f', 1));
    figuresAtLabel_->setText(tr("At threshold %1 (the classification panel's: %2)")
                                 .arg(displayText(figuresThreshold_), displayText(threshold_)));
    const std::vector<ClassAccuracy> classes = m.perClass();
    table_->setRowCount(static_cast<int>(classes.size()));
    for (int r = 0; r < static_cast<int>(classes.size()); ++r) {
        const ClassAccuracy& c = classes[r];
        const QStringList cells{QString::fromStdString(c.name),
                                figureText(c.producersAccuracy),
                                figureText(c.usersAccuracy),
                                figureText(c.f1),
                                figureText(c.iou),
                                QString::number(c.truthPixels)};
        for (int k = 0; k < cells.size(); ++k) {
            auto* item = new QTableWidgetItem(cells[k]);
            if (k > 0) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            table_->setItem(r, k, item);
        }
    }
    table_->resizeColumnsToContents();
    table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
}

void AccuracyDialog::setBusy(bool busy) {
    evaluateButton_->setEnabled(!busy);
    cancelButton_->setEnabled(busy);
    progress_->setVisible(busy);
}

void AccuracyDialog::showError(const QString& message, bool warn) {
    lastError_ = message;
    message_->setStyleSheet(QStringLiteral("color: #b00020;"));
    message_->setText(message);
    if (warn && dialogsEnabled_) QMessageBox::warning(this, tr("Accuracy assessment"), message);
}

void AccuracyDialog::setDialogsEnabled(bool enabled) {
    dialogsEnabled_ = enabled;
    mapPanel_->setDialogsEnabled(enabled);
}

void AccuracyDialog::setMap(std::shared_ptr<const SemanticMap> map) {
    mapPanel_->setMap(std::move(map));
}

void AccuracyDialog::showMapTab() {
    tabs_->setCurrentWidget(mapPanel_);
}

void AccuracyDialog::showClassMapping(const std::vector<EvaluationClass>& truthClasses,
                                      const QString& truthPath) {
    const QVariantMap remembered = QSettings().value(kMappingKey).toMap().value(truthPath).toMap();
    mappingTable_->setRowCount(static_cast<int>(truthClasses.size()));
    for (int r = 0; r < static_cast<int>(truthClasses.size()); ++r) {
        const EvaluationClass& t = truthClasses[r];
        auto* item = new QTableWidgetItem(QString::fromStdString(t.name));
        item->setData(Qt::UserRole, t.value);
        mappingTable_->setItem(r, 0, item);
        auto* combo = new QComboBox;
        combo->setObjectName(QStringLiteral("libraryClassOf%1").arg(t.value));
        combo->addItem(tr("(choose)"), kNotChosen);
        combo->addItem(tr("none (its pixels count as errors)"), 0);
        for (const SpectralClass& c : library_.classes())
            combo->addItem(QString::fromStdString(c.name), c.id);
        // Prefilled only where it is not a guess: the user's own earlier choice for this file, or the one
        // class there is for the one truth value.
        int choice = kNotChosen;
        const QString key = QString::number(t.value);
        if (remembered.contains(key)) {
            const QString name = remembered.value(key).toString();
            const SpectralClass* c = library_.findByName(name.toStdString());
            choice = name.isEmpty() ? 0 : c ? c->id : kNotChosen;
        } else if (truthClasses.size() == 1 && library_.size() == 1)
            choice = library_.classes().front().id;
        combo->setCurrentIndex(std::max(0, combo->findData(choice)));
        mappingTable_->setCellWidget(r, 1, combo);
    }
    mappingTable_->resizeColumnToContents(0);
    // As tall as its rows (up to eight), so the figures below keep their room.
    int height = mappingTable_->horizontalHeader()->sizeHint().height() + 2 * mappingTable_->frameWidth();
    for (int r = 0; r < std::min(mappingTable_->rowCount(), 8); ++r) height += mappingTable_->rowHeight(r);
    mappingTable_->setFixedHeight(height);
    mappingFor_ = truthPath;
    updateClassMappingVisibility();
}

bool AccuracyDialog::classMappingInUse() const {
    const bool library =
        referencesCombo_->currentData().toInt() == static_cast<int>(AccuracyReferences::Library);
    return library && !mappingFor_.isEmpty() && truthEdit_->text().trimmed() == mappingFor_;
}

void AccuracyDialog::updateClassMappingVisibility() {
    mappingBox_->setVisible(classMappingInUse());
}

std::optional<std::map<int, int>> AccuracyDialog::chosenClassMapping(bool& complete) const {
    std::map<int, int> mapping;
    complete = true;
    for (int r = 0; r < mappingTable_->rowCount(); ++r) {
        const int value = mappingTable_->item(r, 0)->data(Qt::UserRole).toInt();
        const int id = static_cast<QComboBox*>(mappingTable_->cellWidget(r, 1))->currentData().toInt();
        if (id == kNotChosen) complete = false;
        mapping[value] = id;
    }
    return mapping;
}

bool AccuracyDialog::chooseLibraryClass(int truthValue, int classId) {
    for (int r = 0; r < mappingTable_->rowCount(); ++r) {
        if (mappingTable_->item(r, 0)->data(Qt::UserRole).toInt() != truthValue) continue;
        auto* combo = static_cast<QComboBox*>(mappingTable_->cellWidget(r, 1));
        const int index = combo->findData(classId);
        if (index < 0) return false;
        combo->setCurrentIndex(index);
        return true;
    }
    return false;
}

QString AccuracyDialog::figuresCsv() const {
    if (!outcome_ || !shownMatrix_) return {};
    const ConfusionMatrix& m = *shownMatrix_;
    const std::string references =
        referencesCombo_->currentData().toInt() == static_cast<int>(AccuracyReferences::ClassMeans)
            ? "class means from the truth"
            : "current library";
    const std::string csv = accuracySummaryCsv(m, {{"classifier", classifierId_},
                                                   {"threshold", csvNumber(figuresThreshold_)},
                                                   {"threshold_unit", info_.unit},
                                                   {"references", references},
                                                   {"class_matching", matchedByText(outcome_->matchedBy)},
                                                   {"truth", evaluatedTruth_.toStdString()}}) +
                            "\n" + confusionReportCsv(m) + "\n" + thresholdSweepCsv(outcome_->sweep);
    return QString::fromStdString(csv);
}

bool AccuracyDialog::exportCsv(const QString& path) {
    if (const QString error = writeFiguresCsv(path, figuresCsv()); !error.isEmpty()) {
        showError(error);
        return false;
    }
    message_->setStyleSheet({});
    message_->setText(tr("Wrote %1").arg(path));
    return true;
}

AccuracyDialog* openAccuracyDialog(QWidget* parent, std::shared_ptr<const Cube> cube,
                                   const SpectralLibrary& library,
                                   std::shared_ptr<const PluginRegistry> registry, ClassificationPanel* panel,
                                   std::shared_ptr<const SemanticMap> map) {
    const std::string id = panel->classifierId();
    // Without a classifier only the Map tab can run; the Frame tab then reports what is missing.
    const ThresholdInfo info = registry->isLoaded(id) ? registry->classifierThreshold(id) : ThresholdInfo{};
    auto* dialog = new AccuracyDialog(std::move(cube), library, std::move(registry), id, panel->threshold(),
                                      info, parent);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setMap(std::move(map));
    QObject::connect(dialog, &AccuracyDialog::thresholdChosen, panel,
                     [panel, info](double natural) { panel->setDisplayThreshold(info.toDisplay(natural)); });
    dialog->show();
    return dialog;
}

}  // namespace spectramap::gui
