#include "livedialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include "formrow.h"
#include "pipeline/liveterrain.h"  // kReplaySourcePluginId
#include "plugin/pluginregistry.h"
#include "plugintexts.h"
#include "sourceoptionsform.h"

namespace spectramap::gui {

LiveDialog::LiveDialog(const PluginRegistry& registry, const QString& suggestedPath, QWidget* parent)
    : QDialog(parent), registry_(registry) {
    setWindowTitle(tr("Live Mapping"));
    source_ = new QComboBox(this);
    for (const std::string& id : registry.loadedIds("source")) {
        const PluginRecord& record = registry.loadedRecord(id);
        source_->addItem(pluginName(record), QString::fromStdString(id));
        source_->setItemData(source_->count() - 1, pluginDescription(record), Qt::ToolTipRole);
    }
    const int replay = source_->findData(QString::fromLatin1(kReplaySourcePluginId));
    if (replay >= 0) source_->setCurrentIndex(replay);
    target_ = new QComboBox(this);
    target_->addItem(tr("Recording (flight, cube folder + telemetry, session file)"),
                     static_cast<int>(SourceRequest::Target::Recording));
    target_->addItem(tr("Live camera"), static_cast<int>(SourceRequest::Target::Camera));
    target_->addItem(tr("Simulated camera (from a recording)"),
                     static_cast<int>(SourceRequest::Target::SimulatedCamera));
    path_ = new QLineEdit(suggestedPath, this);
    path_->setMinimumWidth(360);
    auto* browse = new QPushButton(tr("Browse..."), this);
    auto* pathRow = new QHBoxLayout;
    pathRow->addWidget(path_);
    pathRow->addWidget(browse);
    timing_ = new QComboBox(this);
    timing_->addItem(tr("At the recorded times"), static_cast<int>(ReplayTiming::Recorded));
    timing_->addItem(tr("At a fixed rate"), static_cast<int>(ReplayTiming::FixedRate));
    timing_->addItem(tr("As fast as possible"), static_cast<int>(ReplayTiming::AsFastAsPossible));
    rate_ = new QDoubleSpinBox(this);
    rate_->setRange(0.1, 100);
    rate_->setValue(4.0);  // the Ultris X20 Plus's rate
    rate_->setSuffix(tr(" Hz"));
    loop_ = new QCheckBox(tr("Loop the recording"), this);
    queue_ = new QSpinBox(this);
    queue_->setRange(1, 64);
    queue_->setValue(2);
    queue_->setToolTip(tr("Frames waiting for the pipeline; when it falls behind the oldest are dropped"));
    auto* form = new QFormLayout;
    form->addRow(tr("&Source:"), source_);
    form->addRow(tr("&Open:"), target_);
    addFormRow(form, tr("&Path:"), pathRow, path_);
    options_ = new SourceOptionsForm(this);
    form->addRow(options_);
    form->addRow(tr("Pa&ce:"), timing_);
    form->addRow(tr("&Rate:"), rate_);
    form->addRow(QString(), loop_);
    form->addRow(tr("&Queue:"), queue_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Go Live"));
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getExistingDirectory(this, tr("Recording folder"), path_->text());
        if (!path.isEmpty()) path_->setText(path);
    });
    auto update = [this] {
        rate_->setEnabled(timing_->currentData().toInt() == static_cast<int>(ReplayTiming::FixedRate));
    };
    connect(timing_, &QComboBox::currentIndexChanged, this, update);
    update();
    connect(source_, &QComboBox::currentIndexChanged, this, &LiveDialog::showSourceOptions);
    connect(target_, &QComboBox::currentIndexChanged, this, &LiveDialog::showSourceOptions);
    showSourceOptions();
}

void LiveDialog::showSourceOptions() {
    const std::string id = source_->currentData().toString().toStdString();
    const auto target = static_cast<SourceRequest::Target>(target_->currentData().toInt());
    // Only what applies to the chosen target (a session has no frame rate); what was typed comes back when
    // the option is shown again (the same plugin, another target and back).
    const SourceOptions shown = options_->values();
    if (id != shownSourceId_) typed_.clear();
    for (const std::string& key : id == shownSourceId_ ? shownKeys_ : std::vector<std::string>{}) {
        const auto value = shown.find(key);
        if (value == shown.end())
            typed_.erase(key);  // left empty
        else
            typed_[key] = value->second;
    }
    const std::vector<SourceOptionInfo> declared =
        registry_.isLoaded(id) ? sourceOptionsFor(registry_.loadedRecord(id).sourceOptions, target)
                               : std::vector<SourceOptionInfo>{};
    options_->setDeclaration(declared);
    options_->setValues(typed_);
    shownSourceId_ = id;
    shownKeys_.clear();
    for (const SourceOptionInfo& option : declared) shownKeys_.push_back(option.key);
    options_->setVisible(options_->rowCount() > 0);
    adjustSize();
}

LiveChoice LiveDialog::choice() const {
    LiveChoice c;
    c.sourceId = source_->currentData().toString().toStdString();
    c.request.target = static_cast<SourceRequest::Target>(target_->currentData().toInt());
    c.request.path = path_->text().trimmed().toStdString();
    c.request.timing = static_cast<ReplayTiming>(timing_->currentData().toInt());
    c.request.rateHz = rate_->value();
    c.request.loop = loop_->isChecked();
    c.request.options = options_->values();
    c.queueCapacity = static_cast<std::size_t>(queue_->value());
    return c;
}

}  // namespace spectramap::gui
