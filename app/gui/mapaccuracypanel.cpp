#include "mapaccuracypanel.h"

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
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <ogr_spatialref.h>

#include "accuracywidgets.h"
#include "map/mapevaluationcsv.h"

namespace spectramap::gui {

namespace {
constexpr const char* kTruthKey = "accuracy/mapTruthPath";

QString areaText(double m2) {
    return QString::number(m2, 'f', 1);
}

QString crsName(int epsg) {
    OGRSpatialReference srs;
    if (srs.importFromEPSG(epsg) != OGRERR_NONE || !srs.GetName()) return QStringLiteral("EPSG:%1").arg(epsg);
    return QString::fromUtf8(srs.GetName());
}
}  // namespace

MapAccuracyPanel::MapAccuracyPanel(QWidget* parent) : QWidget(parent) {
    setObjectName("MapAccuracyPanel");
    job_ = new BackgroundJob(this);
    job_->setDetachOnDestroy(true);  // the run holds its own map
    mapLabel_ = new QLabel;
    mapLabel_->setObjectName("mapInfo");
    mapLabel_->setWordWrap(true);
    truthEdit_ = new QLineEdit(QSettings().value(kTruthKey).toString());
    truthEdit_->setObjectName("mapTruthPath");
    truthEdit_->setPlaceholderText(tr("Georeferenced label raster in the map's CRS (0 = unlabelled)"));
    QHBoxLayout* truthRow = truthPathRow(truthEdit_, tr("Map truth raster"));
    auto* form = new QFormLayout;
    form->addRow(tr("Map:"), mapLabel_);
    auto* truthLabel = new QLabel(tr("&Truth raster:"));
    truthLabel->setBuddy(truthEdit_);
    form->addRow(truthLabel, truthRow);
    auto* inputs = new QGroupBox(tr("Stitched map against a georeferenced truth"));
    inputs->setLayout(form);

    const RunRow run = makeRunRow(tr("&Evaluate Map"), "map");
    evaluateButton_ = run.evaluate;
    cancelButton_ = run.cancel;
    progress_ = run.progress;
    message_ = run.message;
    QHBoxLayout* runRow = run.layout;
    connect(evaluateButton_, &QPushButton::clicked, this, &MapAccuracyPanel::evaluate);
    connect(cancelButton_, &QPushButton::clicked, this, &MapAccuracyPanel::cancel);

    accuracyLabel_ = makeFigureLabel("mapAccuracy");
    areaLabel_ = makeFigureLabel("evaluatedArea");
    edgeMeanLabel_ = makeFigureLabel("edgeErrorMean");
    edgeMedianLabel_ = makeFigureLabel("edgeErrorMedian");
    edgeP90Label_ = makeFigureLabel("edgeErrorP90");
    QGridLayout* figures = figureRow({{tr("Overall accuracy"), accuracyLabel_},
                                      {tr("Evaluated area (m²)"), areaLabel_},
                                      {tr("Edge error mean (m)"), edgeMeanLabel_},
                                      {tr("Edge error median (m)"), edgeMedianLabel_},
                                      {tr("Edge error p90 (m)"), edgeP90Label_}});
    auto* note =
        new QLabel(tr("Inside the frames' footprints, on the truth's grid; classes matched by name. "
                      "Edge error: the distance from each class boundary to the nearest boundary "
                      "of the other raster."));
    note->setWordWrap(true);
    table_ = makeFiguresTable("mapPerClassTable", {tr("Class"), tr("IoU"), tr("Truth m²"), tr("Map m²")});
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    exportButton_ = makeExportButton("exportMapCsv", tr("Export map accuracy"),
                                     [this](const QString& path) { exportCsv(path); });
    auto* figuresBox = new QGroupBox(tr("Figures"));
    auto* figuresLayout = new QVBoxLayout(figuresBox);
    figuresLayout->addLayout(figures);
    figuresLayout->addWidget(note);
    figuresLayout->addWidget(table_, 1);
    auto* exportRow = new QHBoxLayout;
    exportRow->addStretch();
    exportRow->addWidget(exportButton_);
    figuresLayout->addLayout(exportRow);

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(inputs);
    layout->addLayout(runRow);
    layout->addWidget(figuresBox, 1);
    setMap(nullptr);
}

MapAccuracyPanel::~MapAccuracyPanel() = default;

void MapAccuracyPanel::setMap(std::shared_ptr<const SemanticMap> map) {
    cancel();
    map_ = std::move(map);
    evaluation_.reset();
    table_->setRowCount(0);
    for (QLabel* label : {accuracyLabel_, areaLabel_, edgeMeanLabel_, edgeMedianLabel_, edgeP90Label_})
        label->setText(QStringLiteral("–"));
    exportButton_->setEnabled(false);
    if (!map_ || map_->footprints().empty()) {
        mapLabel_->setText(tr("none yet: process a flight first (Map > Process Flight)"));
        evaluateButton_->setEnabled(false);
        return;
    }
    mapLabel_->setText(tr("%n frame(s), ", nullptr, static_cast<int>(map_->footprints().size())) +
                       tr("%n feature(s) in %1", nullptr, static_cast<int>(map_->features().size()))
                           .arg(crsName(map_->zone().epsg())));
    evaluateButton_->setEnabled(true);
}

void MapAccuracyPanel::offerTruth(const QString& path) {
    truthEdit_->setText(path);
    message_->setStyleSheet({});
    message_->setText(
        map_ ? tr("%1 is a map-level truth: compare the stitched map with it here (Evaluate Map).").arg(path)
             : tr("%1 is a map-level truth: process a flight first (Map > Process Flight), then "
                  "compare its stitched map with it here.")
                   .arg(path));
}

void MapAccuracyPanel::evaluate() {
    cancel();
    if (!map_) {
        showError(tr("There is no map: process a flight first (Map > Process Flight)."));
        emit evaluationFinished(false);
        return;
    }
    const QString truthPath = truthEdit_->text().trimmed();
    if (!truthPath.isEmpty()) QSettings().setValue(kTruthKey, truthPath);
    std::shared_ptr<const SemanticMap> map = map_;
    setBusy(true);
    message_->setStyleSheet({});
    message_->setText(tr("Comparing the map with the truth..."));
    evaluatedTruth_ = truthPath;
    job_->start([map, truthPath](JobContext&) { return runMapAccuracy(*map, truthPath); },
                [this](MapAccuracyOutcome outcome) { onDone(std::move(outcome)); });
}

void MapAccuracyPanel::cancel() {
    if (!job_->isRunning()) return;
    job_->drop();  // forget the run without waiting: its result is dropped when it ends
    setBusy(false);
    message_->setText(tr("Canceled."));
    emit evaluationFinished(false);
}

void MapAccuracyPanel::onDone(MapAccuracyOutcome outcome) {
    setBusy(false);
    if (!outcome.ok()) {
        showError(outcome.error);
        emit evaluationFinished(false);
        return;
    }
    evaluation_ = std::move(outcome.evaluation);
    showFigures();
    message_->setStyleSheet({});
    message_->setText(
        tr("Evaluated %1 m² inside %n footprint(s).", nullptr, static_cast<int>(map_->footprints().size()))
            .arg(areaText(evaluation_->evaluatedAreaM2)));
    exportButton_->setEnabled(true);
    lastError_.clear();
    emit evaluationFinished(true);
}

void MapAccuracyPanel::showFigures() {
    const MapEvaluation& e = *evaluation_;
    accuracyLabel_->setText(figureText(e.accuracy));
    areaLabel_->setText(areaText(e.evaluatedAreaM2));
    edgeMeanLabel_->setText(figureText(e.edgeErrorMeanM, 2));
    edgeMedianLabel_->setText(figureText(e.edgeErrorMedianM, 2));
    edgeP90Label_->setText(figureText(e.edgeErrorP90M, 2));
    table_->setRowCount(static_cast<int>(e.classes.size()));
    for (int r = 0; r < static_cast<int>(e.classes.size()); ++r) {
        const ClassAgreement& c = e.classes[r];
        const QStringList cells{QString::fromStdString(c.name), figureText(c.iou), areaText(c.truthAreaM2),
                                areaText(c.mapAreaM2)};
        for (int k = 0; k < cells.size(); ++k) {
            auto* item = new QTableWidgetItem(cells[k]);
            if (k > 0) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            table_->setItem(r, k, item);
        }
    }
}

void MapAccuracyPanel::setBusy(bool busy) {
    evaluateButton_->setEnabled(!busy && map_);
    cancelButton_->setEnabled(busy);
    progress_->setVisible(busy);
}

void MapAccuracyPanel::showError(const QString& message) {
    lastError_ = message;
    message_->setStyleSheet(QStringLiteral("color: #b00020;"));
    message_->setText(message);
    if (dialogsEnabled_) QMessageBox::warning(this, tr("Map accuracy"), message);
}

QString MapAccuracyPanel::figuresCsv() const {
    if (!evaluation_) return {};
    return QString::fromStdString(
        mapEvaluationCsv(*evaluation_, {{"truth", evaluatedTruth_.toStdString()},
                                        {"frames", std::to_string(map_ ? map_->footprints().size() : 0)},
                                        {"class_matching", "by name"}}));
}

bool MapAccuracyPanel::exportCsv(const QString& path) {
    if (const QString error = writeFiguresCsv(path, figuresCsv()); !error.isEmpty()) {
        showError(error);
        return false;
    }
    message_->setStyleSheet({});
    message_->setText(tr("Wrote %1").arg(path));
    return true;
}

}  // namespace spectramap::gui
