#include "classthresholdtable.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QHeaderView>

namespace spectramap::gui {

ClassThresholdTable::ClassThresholdTable(QWidget* parent) : QTableWidget(parent) {
    setObjectName("classThresholdTable");
    setColumnCount(2);
    setHorizontalHeaderLabels({tr("Class"), tr("Own threshold")});
    horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    verticalHeader()->hide();
    setSelectionMode(QAbstractItemView::NoSelection);
    setToolTip(tr("Check a class to give it its own threshold instead of the global one"));
}

void ClassThresholdTable::setClasses(const SpectralLibrary& library) {
    std::vector<std::pair<int, QString>> classes;
    for (const SpectralClass& cls : library.classes())
        classes.emplace_back(cls.id, QString::fromStdString(cls.name));
    if (classes == classes_) return;  // keep the editors (and the user's focus) when nothing changed
    classes_ = std::move(classes);
    rebuild();
}

void ClassThresholdTable::setThresholdInfo(const std::optional<ThresholdInfo>& info, double defaultNatural) {
    info_ = info;
    defaultNatural_ = defaultNatural;
    rebuild();
}

void ClassThresholdTable::setGlobalThreshold(double natural) {
    if (natural == defaultNatural_) return;
    defaultNatural_ = natural;
    // Rows without a value of their own show (and start from) the global threshold as it is now.
    for (int row = 0; row < rowCount(); ++row) {
        const int id = classes_[row].first;
        if (values_.count(id)) continue;
        if (auto* spin = qobject_cast<QDoubleSpinBox*>(cellWidget(row, 1))) {
            const QSignalBlocker blocker(spin);
            spin->setValue(info_ ? info_->toDisplay(natural) : natural);
        }
    }
}

std::map<int, double> ClassThresholdTable::overrides() const {
    std::map<int, double> out;
    for (const auto& [id, name] : classes_) {
        const auto on = enabled_.find(id);
        if (on != enabled_.end() && on->second)
            out[id] = values_.count(id) ? values_.at(id) : defaultNatural_;
    }
    return out;
}

void ClassThresholdTable::setOverride(int classId, std::optional<double> natural) {
    enabled_[classId] = natural.has_value();
    if (natural) values_[classId] = *natural;
    rebuild();
    emit overridesChanged();
}

void ClassThresholdTable::rebuild() {
    rebuilding_ = true;
    setRowCount(static_cast<int>(classes_.size()));
    for (int row = 0; row < rowCount(); ++row) {
        // Plain variables, not a structured binding: clang 14 cannot capture bindings in the lambdas below.
        const int id = classes_[row].first;
        const QString name = classes_[row].second;
        auto* check = new QCheckBox(name, this);
        check->setChecked(enabled_.count(id) && enabled_[id]);
        setCellWidget(row, 0, check);
        auto* spin = new QDoubleSpinBox(this);
        spin->setDecimals(3);
        spin->setKeyboardTracking(false);
        if (info_) {
            spin->setRange(info_->toDisplay(info_->min), info_->toDisplay(info_->max));
            spin->setSuffix(QStringLiteral(" ") + QString::fromStdString(info_->displayUnit));
            spin->setSingleStep(std::max((spin->maximum() - spin->minimum()) / 200.0, 0.001));
        }
        const double natural = values_.count(id) ? values_[id] : defaultNatural_;
        spin->setValue(info_ ? info_->toDisplay(natural) : natural);
        spin->setEnabled(check->isChecked());
        setCellWidget(row, 1, spin);
        connect(check, &QCheckBox::toggled, this, [this, id, spin](bool on) {
            if (rebuilding_) return;
            enabled_[id] = on;
            spin->setEnabled(on);
            if (!values_.count(id)) values_[id] = info_ ? info_->fromDisplay(spin->value()) : spin->value();
            emit overridesChanged();
        });
        connect(spin, &QDoubleSpinBox::valueChanged, this, [this, id](double display) {
            if (rebuilding_) return;
            values_[id] = info_ ? info_->fromDisplay(display) : display;
            if (enabled_.count(id) && enabled_[id]) emit overridesChanged();
        });
    }
    rebuilding_ = false;
}

}  // namespace spectramap::gui
