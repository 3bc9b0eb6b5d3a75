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
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <cmath>
#include <string_view>

#include "classificationpanel.h"
#include "confusionheatmap.h"
#include "evaluate/accuracycsv.h"
#include "plugin/pluginregistry.h"
#include "plugintexts.h"
#include "sweepplot.h"
#include "util/atomicfile.h"
#include "util/error.h"
#include "util/feedback.h"

namespace spectramap::gui {

namespace {
constexpr int kSweepPointsByDefault = 50;
constexpr double kMaxSweepPoints = 10000;

// (to - from) / n rounded to 1, 2 or 5 times a power of ten, so the sweep's thresholds read well.
double niceStep(double span, int n) {
    if (!(span > 0)) return 1.0;
    const double raw = span / n;
    const double power = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0})
        if (raw <= m * power * 1.0000001) return m * power;
    return 10.0 * power;
}

QString figure(double v, int decimals = 3) {
    return std::isnan(v) ? QStringLiteral("–") : QString::number(v, 'f', decimals);
}

QLabel* makeFigure(const QString& objectName) {
    auto* label = new QLabel(QStringLiteral("–"));
    label->setObjectName(objectName);
    QFont font = label->font();
    font.setPointSizeF(font.pointSizeF() * 1.6);
    font.setBold(true);
    label->setFont(font);
    label->setAlignment(Qt::AlignCenter);
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    return label;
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
    const QString unit = QString::fromStdString(info_.displayUnit);
    const QString suffix = unit.isEmpty() ? QString() : QStringLiteral(" ") + unit;

    // Inputs.
    truthEdit_ = new QLineEdit;
    truthEdit_->setObjectName("truthPath");
    truthEdit_->setPlaceholderText(tr("Label raster of the cube's size (0 = unlabelled)"));
    auto* browse = new QPushButton(tr("&Browse..."));
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString path =
            QFileDialog::getOpenFileName(this, tr("Truth raster"), truthEdit_->text(),
                                         tr("Label rasters (*.tif *.tiff *.hdr *.img);;All files (*)"));
        if (!path.isEmpty()) truthEdit_->setText(path);
    });
    auto* truthRow = new QHBoxLayout;
    truthRow->addWidget(truthEdit_, 1);
    truthRow->addWidget(browse);

    referencesCombo_ = new QComboBox;
    referencesCombo_->setObjectName("references");
    referencesCombo_->addItem(
        tr("Current library (%n class(es))", nullptr, static_cast<int>(library_.size())),
        static_cast<int>(AccuracyReferences::Library));
    referencesCombo_->addItem(tr("Class means from the truth"),
                              static_cast<int>(AccuracyReferences::ClassMeans));
    if (library_.empty()) referencesCombo_->setCurrentIndex(1);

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

    evaluateButton_ = new QPushButton(tr("&Evaluate"));
    evaluateButton_->setObjectName("evaluate");
    evaluateButton_->setDefault(true);
    cancelButton_ = new QPushButton(tr("&Cancel"));
    cancelButton_->setObjectName("cancel");
    cancelButton_->setEnabled(false);
    progress_ = new QProgressBar;
    progress_->setRange(0, 0);  // busy indicator: the classifier reports no overall progress
    progress_->setMaximumWidth(160);
    progress_->setTextVisible(false);
    progress_->setVisible(false);
    message_ = new QLabel;
    message_->setObjectName("message");
    message_->setWordWrap(true);
    message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto* runRow = new QHBoxLayout;
    runRow->addWidget(evaluateButton_);
    runRow->addWidget(cancelButton_);
    runRow->addWidget(progress_);
    runRow->addWidget(message_, 1);
    connect(evaluateButton_, &QPushButton::clicked, this, &AccuracyDialog::evaluate);
    connect(cancelButton_, &QPushButton::clicked, this, &AccuracyDialog::cancel);

    // Results: heat map | figures and per-class table; the sweep below.
    heatMap_ = new ConfusionHeatMap;
    heatMap_->setObjectName("confusionHeatMap");
    auto* matrixBox = new QGroupBox(tr("Confusion matrix (pixels)"));
    auto* matrixLayout = new QVBoxLayout(matrixBox);
    matrixLayout->addWidget(heatMap_);

    oaLabel_ = makeFigure("overallAccuracy");
    kappaLabel_ = makeFigure("kappa");
    iouLabel_ = makeFigure("meanIou");
    unknownLabel_ = makeFigure("unknownFraction");
    auto* figures = new QGridLayout;
    int column = 0;
    for (auto [caption, label] : {std::pair{tr("Overall accuracy"), oaLabel_},
                                  {tr("Kappa"), kappaLabel_},
                                  {tr("Mean IoU"), iouLabel_},
                                  {tr("Unknown"), unknownLabel_}}) {
        auto* captionLabel = new QLabel(caption);
        captionLabel->setAlignment(Qt::AlignCenter);
        figures->addWidget(label, 0, column);
        figures->addWidget(captionLabel, 1, column++);
    }
    figuresAtLabel_ = new QLabel;
    figuresAtLabel_->setObjectName("figuresAt");
    table_ = new QTableWidget(0, 6);
    table_->setObjectName("perClassTable");
    table_->setHorizontalHeaderLabels(
        {tr("Class"), tr("Producer's"), tr("User's"), tr("F1"), tr("IoU"), tr("Truth pixels")});
    table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    table_->verticalHeader()->setVisible(false);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setAlternatingRowColors(true);
    exportButton_ = new QPushButton(tr("E&xport CSV..."));
    exportButton_->setObjectName("exportCsv");
    exportButton_->setEnabled(false);
    connect(exportButton_, &QPushButton::clicked, this, [this] {
        const QString path =
            QFileDialog::getSaveFileName(this, tr("Export accuracy figures"), {}, tr("CSV (*.csv)"));
        if (!path.isEmpty()) exportCsv(path);
    });
    auto* figuresBox = new QGroupBox(tr("Figures"));
    auto* figuresLayout = new QVBoxLayout(figuresBox);
    figuresLayout->addLayout(figures);
    figuresLayout->addWidget(figuresAtLabel_);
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

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(inputs);
    layout->addLayout(runRow);
    layout->addWidget(results, 1);
    layout->addWidget(buttons);
    resize(1280, 860);
}

AccuracyDialog::~AccuracyDialog() {
    // The job holds its own references to cube, registry and feedback: it may finish after the dialog.
    if (feedback_) feedback_->cancel();
    if (watcher_) watcher_->disconnect(this);
}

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
    auto feedback = std::make_shared<Feedback>();
    feedback_ = feedback;
    std::shared_ptr<const PluginRegistry> registry = registry_;
    watcher_ = std::make_unique<QFutureWatcher<AccuracyOutcome>>();
    connect(watcher_.get(), &QFutureWatcher<AccuracyOutcome>::finished, this, &AccuracyDialog::onDone);
    setBusy(true);
    message_->setText(tr("Classifying and evaluating..."));
    watcher_->setFuture(QtConcurrent::run(
        [registry, request, feedback] { return runAccuracy(*registry, *request, feedback.get()); }));
}

void AccuracyDialog::cancel() {
    if (!feedback_) return;
    feedback_->cancel();
    // Forget the run without waiting: its result is dropped when it ends.
    watcher_->disconnect(this);
    watcher_.release()->deleteLater();  // the watcher may not outlive its future's end; deleteLater is safe
    feedback_.reset();
    setBusy(false);
    message_->setText(tr("Canceled."));
    emit evaluationFinished(false);
}

void AccuracyDialog::reject() {
    cancel();
    QDialog::reject();
}

void AccuracyDialog::onDone() {
    AccuracyOutcome outcome = watcher_->result();
    watcher_.reset();
    feedback_.reset();
    setBusy(false);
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
    oaLabel_->setText(figure(m.overallAccuracy()));
    kappaLabel_->setText(figure(m.kappa()));
    iouLabel_->setText(figure(m.meanIou()));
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
                                figure(c.producersAccuracy),
                                figure(c.usersAccuracy),
                                figure(c.f1),
                                figure(c.iou),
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

void AccuracyDialog::showError(const QString& message) {
    lastError_ = message;
    message_->setStyleSheet(QStringLiteral("color: #b00020;"));
    message_->setText(message);
    if (dialogsEnabled_) QMessageBox::warning(this, tr("Accuracy assessment"), message);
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
                                                   {"truth", truthEdit_->text().toStdString()}}) +
                            "\n" + confusionReportCsv(m) + "\n" + thresholdSweepCsv(outcome_->sweep);
    return QString::fromStdString(csv);
}

bool AccuracyDialog::exportCsv(const QString& path) {
    const QByteArray data = figuresCsv().toUtf8();
    if (data.isEmpty()) {
        showError(tr("Nothing to export yet: evaluate first."));
        return false;
    }
    try {
        writeFileAtomically(path.toStdString(),
                            std::string_view(data.constData(), static_cast<std::size_t>(data.size())));
    } catch (const Error& e) {
        showError(tr("Cannot write the figures: %1").arg(QString::fromStdString(e.what())));
        return false;
    }
    message_->setStyleSheet({});
    message_->setText(tr("Wrote %1").arg(path));
    return true;
}

AccuracyDialog* openAccuracyDialog(QWidget* parent, std::shared_ptr<const Cube> cube,
                                   const SpectralLibrary& library,
                                   std::shared_ptr<const PluginRegistry> registry,
                                   ClassificationPanel* panel) {
    const std::string id = panel->classifierId();
    const ThresholdInfo info = registry->classifierThreshold(id);
    auto* dialog = new AccuracyDialog(std::move(cube), library, std::move(registry), id, panel->threshold(),
                                      info, parent);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    QObject::connect(dialog, &AccuracyDialog::thresholdChosen, panel,
                     [panel, info](double natural) { panel->setDisplayThreshold(info.toDisplay(natural)); });
    dialog->show();
    return dialog;
}

}  // namespace spectramap::gui
