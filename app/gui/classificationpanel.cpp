#include "classificationpanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QTabWidget>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <map>

#include "bandselectionform.h"
#include "classthresholdtable.h"
#include "labeloverlay.h"
#include "plugin/pluginregistry.h"
#include "plugintexts.h"
#include "segment/approximationchoice.h"

namespace spectramap::gui {

namespace {
constexpr int kSliderSteps = 1000;

QIcon swatch(const QColor& colour) {
    QPixmap pixmap(14, 14);
    pixmap.fill(colour);
    return QIcon(pixmap);
}
}  // namespace

ClassificationPanel::ClassificationPanel(QWidget* parent) : QWidget(parent) {
    classifierCombo_ = new QComboBox(this);
    classifierCombo_->setObjectName("classifierCombo");
    thresholdSpin_ = new QDoubleSpinBox(this);
    thresholdSpin_->setObjectName("thresholdSpin");
    thresholdSpin_->setDecimals(3);
    thresholdSpin_->setKeyboardTracking(false);
    thresholdSlider_ = new QSlider(Qt::Horizontal, this);
    thresholdSlider_->setObjectName("thresholdSlider");
    thresholdSlider_->setRange(0, kSliderSteps);
    unitLabel_ = new QLabel(this);
    opacitySlider_ = new QSlider(Qt::Horizontal, this);
    opacitySlider_->setObjectName("opacitySlider");
    opacitySlider_->setRange(0, 100);
    opacitySlider_->setValue(50);
    edgesCheck_ = new QCheckBox(tr("Show edge image"), this);
    edgesCheck_->setObjectName("edgesCheck");
    legend_ = new QListWidget(this);
    legend_->setObjectName("legendList");
    statusLabel_ = new QLabel(tr("No classification yet"), this);
    statusLabel_->setWordWrap(true);

    classThresholds_ = new ClassThresholdTable(this);
    bandSelection_ = new BandSelectionForm(this);

    minAreaSpin_ = new QDoubleSpinBox(this);
    minAreaSpin_->setObjectName("minAreaSpin");
    minAreaSpin_->setRange(0, 10000);
    minAreaSpin_->setDecimals(3);
    minAreaSpin_->setValue(0.1);
    minAreaSpin_->setSuffix(tr(" m²"));
    minAreaSpin_->setSpecialValueText(tr("off"));
    minAreaSpin_->setKeyboardTracking(false);
    minAreaSpin_->setToolTip(
        tr("Regions smaller than this on the ground are absorbed by their neighbour "
           "(the paper's size filter, Eq. 1)"));
    majoritySpin_ = new QSpinBox(this);
    majoritySpin_->setObjectName("majoritySpin");
    majoritySpin_->setRange(1, 15);
    majoritySpin_->setSingleStep(2);  // odd windows only
    majoritySpin_->setValue(1);
    majoritySpin_->setSpecialValueText(tr("off"));
    majoritySpin_->setSuffix(tr(" px"));
    majoritySpin_->setKeyboardTracking(false);
    majoritySpin_->setToolTip(
        tr("Before the size filter, each pixel takes the most frequent class of the window around it"));
    approximationCombo_ = new QComboBox(this);
    approximationCombo_->setObjectName("approximationCombo");
    approximationCombo_->addItem(tr("Thickness (paper)"), QStringLiteral("thickness"));
    approximationCombo_->addItem(tr("Douglas-Peucker"), QStringLiteral("dp"));
    approximationCombo_->addItem(tr("Exact pixel boundaries"), QStringLiteral("none"));
    toleranceSpin_ = new QDoubleSpinBox(this);
    toleranceSpin_->setObjectName("toleranceSpin");
    toleranceSpin_->setRange(0.1, 200);
    toleranceSpin_->setDecimals(1);
    toleranceSpin_->setValue(2.0);
    toleranceSpin_->setSuffix(tr(" px"));
    toleranceSpin_->setKeyboardTracking(false);
    toleranceSpin_->setToolTip(tr("The largest distance of a dropped vertex from the simplified boundary"));
    exactPolygonsCheck_ = new QCheckBox(tr("Polygons before approximation"), this);
    exactPolygonsCheck_->setObjectName("exactPolygonsCheck");
    approxPolygonsCheck_ = new QCheckBox(tr("Polygons after approximation"), this);
    approxPolygonsCheck_->setObjectName("approxPolygonsCheck");
    approxPolygonsCheck_->setChecked(true);
    heightSpin_ = new QDoubleSpinBox(this);
    heightSpin_->setRange(0.1, 10000);
    heightSpin_->setValue(40);
    heightSpin_->setSuffix(tr(" m AGL"));
    fovSpin_ = new QDoubleSpinBox(this);
    fovSpin_->setRange(0.1, 179.9);
    fovSpin_->setValue(35);
    fovSpin_->setSuffix(tr(" °"));

    auto* form = new QFormLayout;
    form->addRow(tr("Classifier"), classifierCombo_);
    form->addRow(unitLabel_, thresholdSpin_);
    form->addRow(thresholdSlider_);  // the whole width: more pixels, finer steps
    form->addRow(tr("Overlay opacity"), opacitySlider_);
    form->addRow(QString(), edgesCheck_);

    auto* vectorForm = new QFormLayout;
    vectorForm->addRow(tr("Majority filter"), majoritySpin_);
    vectorForm->addRow(tr("Minimum area"), minAreaSpin_);
    vectorForm->addRow(tr("Approximation"), approximationCombo_);
    vectorForm->addRow(tr("Thickness"), toleranceSpin_);
    vectorForm->addRow(QString(), exactPolygonsCheck_);
    vectorForm->addRow(QString(), approxPolygonsCheck_);
    vectorForm->addRow(tr("Camera height"), heightSpin_);
    vectorForm->addRow(tr("Field of view"), fovSpin_);
    auto* vectorPage = new QWidget(this);
    auto* vectorLayout = new QVBoxLayout(vectorPage);
    vectorLayout->addLayout(vectorForm);
    vectorLayout->addStretch();

    auto* tabs = new QTabWidget(this);
    tabs->setObjectName("classificationTabs");
    tabs->addTab(legend_, tr("Legend"));
    tabs->addTab(classThresholds_, tr("Per-class thresholds"));
    tabs->addTab(vectorPage, tr("Polygons"));
    tabs->addTab(bandSelection_, tr("Bands"));
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(tabs, 1);
    layout->addWidget(statusLabel_);

    debounce_ = new QTimer(this);
    debounce_->setSingleShot(true);
    debounce_->setInterval(kDebounceMs);
    connect(debounce_, &QTimer::timeout, this, &ClassificationPanel::runRequested);
    connect(classifierCombo_, &QComboBox::currentIndexChanged, this, &ClassificationPanel::classifierChanged);
    connect(bandSelection_, &BandSelectionForm::selectionChanged, this, &ClassificationPanel::scheduleRun);
    connect(thresholdSpin_, &QDoubleSpinBox::valueChanged, this, [this] {
        syncSliderFromSpin();
        scheduleRun();
    });
    connect(thresholdSlider_, &QSlider::valueChanged, this, &ClassificationPanel::syncSpinFromSlider);
    connect(opacitySlider_, &QSlider::valueChanged, this,
            [this](int value) { emit opacityChanged(value / 100.0); });
    connect(edgesCheck_, &QCheckBox::toggled, this, &ClassificationPanel::edgesToggled);
    connect(classThresholds_, &ClassThresholdTable::overridesChanged, this,
            &ClassificationPanel::scheduleRun);
    for (QDoubleSpinBox* spin : {minAreaSpin_, toleranceSpin_, heightSpin_, fovSpin_})
        connect(spin, &QDoubleSpinBox::valueChanged, this, &ClassificationPanel::scheduleRun);
    connect(majoritySpin_, &QSpinBox::valueChanged, this, &ClassificationPanel::scheduleRun);
    connect(approximationCombo_, &QComboBox::currentIndexChanged, this, [this] {
        toleranceSpin_->setEnabled(approximation().has_value());
        scheduleRun();
    });
    connect(exactPolygonsCheck_, &QCheckBox::toggled, this, &ClassificationPanel::polygonsToggled);
    connect(approxPolygonsCheck_, &QCheckBox::toggled, this, &ClassificationPanel::polygonsToggled);
    setLegend({});
}

void ClassificationPanel::setRegistry(const PluginRegistry& registry) {
    registry_ = &registry;
    const QSignalBlocker blocker(classifierCombo_);
    classifierCombo_->clear();
    for (const std::string& id : registry.loadedIds("classifier")) {
        const PluginRecord& record = registry.loadedRecord(id);
        classifierCombo_->addItem(pluginName(record), QString::fromStdString(id));
        classifierCombo_->setItemData(classifierCombo_->count() - 1, pluginDescription(record),
                                      Qt::ToolTipRole);
    }
    if (classifierCombo_->count() == 0) {
        setStatus(tr("No classifier plugins are loaded (see Help > About Plugins)"));
        return;
    }
    const int sam = classifierCombo_->findData(QStringLiteral("classifiers.sam"));
    classifierCombo_->setCurrentIndex(sam >= 0 ? sam : 0);
    classifierChanged();
}

std::string ClassificationPanel::classifierId() const {
    return classifierCombo_->currentData().toString().toStdString();
}

bool ClassificationPanel::selectClassifier(const std::string& id) {
    const int index = classifierCombo_->findData(QString::fromStdString(id));
    if (index < 0) return false;
    classifierCombo_->setCurrentIndex(index);
    return true;
}

void ClassificationPanel::classifierChanged() {
    thresholdInfo_.reset();
    if (registry_ && !classifierId().empty()) thresholdInfo_ = registry_->classifierThreshold(classifierId());
    if (!thresholdInfo_) return;
    const ThresholdInfo& info = *thresholdInfo_;
    const double lo = info.toDisplay(info.min);
    const double hi = info.toDisplay(info.max);
    const QString unit = QString::fromStdString(info.displayUnit);
    unitLabel_->setText(tr("Threshold (%1)").arg(unit));
    unitLabel_->setToolTip(thresholdDescription(info));
    {
        const QSignalBlocker blocker(thresholdSpin_);
        thresholdSpin_->setRange(lo, hi);
        thresholdSpin_->setSingleStep(std::max((hi - lo) / 200.0, 0.001));
        thresholdSpin_->setSuffix(QStringLiteral(" ") + unit);
        thresholdSpin_->setToolTip(thresholdDescription(info));
        thresholdSpin_->setValue(info.toDisplay(info.defaultValue));
    }
    syncSliderFromSpin();
    classThresholds_->setThresholdInfo(thresholdInfo_, info.defaultValue);
    scheduleRun();
}

// The slider spans the useful part of the range (up to four times the plugin's default, or the value typed
// in the spin box if larger) on a quadratic scale, so a pixel of travel near the default is a small step
// (about 0.2 deg for SAM at 14 deg where a linear slider over 0-90 deg moved 0.8 deg); the spin box takes
// any value of the full range.
double ClassificationPanel::sliderTopDisplay() const {
    const double lo = thresholdSpin_->minimum(), hi = thresholdSpin_->maximum();
    double top = thresholdInfo_ ? thresholdInfo_->toDisplay(thresholdInfo_->defaultValue) * 4 : hi;
    if (!(top > lo)) top = hi;
    return std::min(hi, std::max(top, thresholdSpin_->value()));
}

void ClassificationPanel::syncSliderFromSpin() {
    const double lo = thresholdSpin_->minimum();
    const double top = sliderTopDisplay();
    const double t = top > lo ? std::clamp((thresholdSpin_->value() - lo) / (top - lo), 0.0, 1.0) : 0.0;
    const QSignalBlocker blocker(thresholdSlider_);
    thresholdSlider_->setValue(static_cast<int>(std::lround(std::sqrt(t) * kSliderSteps)));
    classThresholds_->setGlobalThreshold(threshold());
}

void ClassificationPanel::syncSpinFromSlider(int position) {
    const double lo = thresholdSpin_->minimum();
    const double top = sliderTopDisplay();
    const double p = static_cast<double>(position) / kSliderSteps;
    thresholdSpin_->setValue(lo + (top - lo) * p * p);  // schedules the run
}

double ClassificationPanel::threshold() const {
    return thresholdInfo_ ? thresholdInfo_->fromDisplay(thresholdSpin_->value()) : thresholdSpin_->value();
}

void ClassificationPanel::setDisplayThreshold(double value) {
    thresholdSpin_->setValue(value);
}

double ClassificationPanel::displayThreshold() const {
    return thresholdSpin_->value();
}

double ClassificationPanel::overlayOpacity() const {
    return opacitySlider_->value() / 100.0;
}

bool ClassificationPanel::edgesShown() const {
    return edgesCheck_->isChecked();
}

std::map<int, double> ClassificationPanel::classThresholds() const {
    return classThresholds_->overrides();
}

double ClassificationPanel::minAreaM2() const {
    return minAreaSpin_->value();
}

std::optional<ApproximationMethod> ClassificationPanel::approximation() const {
    return approximationChoiceFromName(approximationCombo_->currentData().toString().toStdString())
        .value_or(ApproximationMethod::Thickness);
}

double ClassificationPanel::tolerancePx() const {
    return toleranceSpin_->value();
}

bool ClassificationPanel::exactPolygonsShown() const {
    return exactPolygonsCheck_->isChecked();
}

bool ClassificationPanel::approximatedPolygonsShown() const {
    return approxPolygonsCheck_->isChecked();
}

void ClassificationPanel::setFrameGeometry(std::optional<double> heightAglM, std::optional<double> fovDeg) {
    const QSignalBlocker b1(heightSpin_), b2(fovSpin_);
    if (heightAglM) heightSpin_->setValue(*heightAglM);
    if (fovDeg) fovSpin_->setValue(*fovDeg);
    heightSpin_->setReadOnly(heightAglM.has_value());
    fovSpin_->setReadOnly(fovDeg.has_value());
    const QString fromTelemetry = tr("From the flight's telemetry");
    heightSpin_->setToolTip(heightAglM ? fromTelemetry
                                       : tr("Camera height above ground, for the area filter"));
    fovSpin_->setToolTip(fovDeg ? fromTelemetry : tr("Camera field of view, for the area filter"));
}

double ClassificationPanel::heightAglM() const {
    return heightSpin_->value();
}

double ClassificationPanel::fovDeg() const {
    return fovSpin_->value();
}

void ClassificationPanel::setLegend(const SpectralLibrary& library, const ClassificationResult* result) {
    classThresholds_->setClasses(library);
    std::map<int, std::size_t> counts;
    if (result)
        for (std::uint16_t label : result->labels) ++counts[label];
    const double total = result && !result->labels.empty() ? static_cast<double>(result->labels.size()) : 0.0;
    auto share = [&](int id) {
        return total > 0 ? QStringLiteral("  (%1 %)").arg(100.0 * counts[id] / total, 0, 'f', 1) : QString();
    };
    legend_->clear();
    auto* unknown = new QListWidgetItem(swatch(Qt::black), tr("Unknown") + share(0), legend_);
    unknown->setData(Qt::UserRole, 0);
    for (const SpectralClass& cls : library.classes()) {
        auto* item = new QListWidgetItem(swatch(toQColor(cls.colour)),
                                         QString::fromStdString(cls.name) + share(cls.id), legend_);
        item->setData(Qt::UserRole, cls.id);
        item->setToolTip(QString::fromStdString(cls.instanceLabel));
    }
}

void ClassificationPanel::setShownCube(std::shared_ptr<const Cube> cube, std::optional<BandMask> dataBands,
                                       const QString& problem) {
    bandSelection_->setCube(std::move(cube), std::move(dataBands), problem);
}

void ClassificationPanel::setStatus(const QString& text) {
    statusLabel_->setText(text);
}

QString ClassificationPanel::status() const {
    return statusLabel_->text();
}

void ClassificationPanel::scheduleRun() {
    debounce_->start();
    emit settingsChanged();
}

ClassificationSettings ClassificationPanel::settings() const {
    ClassificationSettings s;
    ClassifyOptions& classify = s.pipeline.classify;
    classify.classifierId = classifierId();
    classify.threshold = threshold();
    classify.classThresholds = classThresholds();
    classify.bandSelection = bandSelection_->selection();
    SegmentOptions& segment = s.pipeline.segment;
    segment.majorityPx = majoritySpin_->value() > 1 ? (majoritySpin_->value() | 1) : 0;  // odd windows
    segment.minAreaM2 = minAreaM2();
    segment.approximation = approximation();
    segment.tolerancePx = tolerancePx();
    s.thresholdDisplay = displayThreshold();
    s.heightAglM = heightAglM();
    s.fovDeg = fovDeg();
    return s;
}

void ClassificationPanel::setSettings(const ClassificationSettings& s) {
    const ClassifyOptions& classify = s.pipeline.classify;
    if (!classify.classifierId.empty()) selectClassifier(classify.classifierId);
    setDisplayThreshold(s.thresholdDisplay);
    for (const auto& [id, t] : classify.classThresholds) classThresholds_->setOverride(id, t);
    bandSelection_->setSelection(classify.bandSelection);
    const SegmentOptions& segment = s.pipeline.segment;
    majoritySpin_->setValue(std::max(1, segment.majorityPx));
    minAreaSpin_->setValue(segment.minAreaM2);
    const int approximation =
        approximationCombo_->findData(QString::fromStdString(approximationChoiceName(segment.approximation)));
    if (approximation >= 0) approximationCombo_->setCurrentIndex(approximation);
    toleranceSpin_->setValue(segment.tolerancePx);
    if (!heightSpin_->isReadOnly()) heightSpin_->setValue(s.heightAglM);
    if (!fovSpin_->isReadOnly()) fovSpin_->setValue(s.fovDeg);
}

}  // namespace spectramap::gui
