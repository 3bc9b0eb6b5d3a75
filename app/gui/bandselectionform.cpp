#include "bandselectionform.h"

#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QTableWidget>
#include <QVBoxLayout>

#include "cube/cube.h"
#include "util/error.h"

namespace spectramap::gui {

namespace {

QString reasonText(BandUse use) {
    switch (use) {
        case BandUse::BadBandList:
            return BandSelectionForm::tr("bad in the header's band list (bbl)");
        case BandUse::NoData:
            return BandSelectionForm::tr("no data in any pixel");
        case BandUse::Excluded:
            return BandSelectionForm::tr("left out by the selection");
        case BandUse::Kept:
            break;
    }
    return {};
}

void markInvalid(QLineEdit* edit, const QString& problem) {
    edit->setStyleSheet(problem.isEmpty() ? QString() : QStringLiteral("QLineEdit { color: #c0392b; }"));
    edit->setToolTip(problem.isEmpty() ? edit->placeholderText() : problem);
}

}  // namespace

BandSelectionForm::BandSelectionForm(QWidget* parent) : QWidget(parent) {
    excludeNmEdit_ = new QLineEdit(this);
    excludeNmEdit_->setObjectName("excludeNmEdit");
    excludeNmEdit_->setPlaceholderText(tr("none; e.g. 1340-1460, 1790-1960"));
    excludeNmEdit_->setToolTip(excludeNmEdit_->placeholderText());
    bandsEdit_ = new QLineEdit(this);
    bandsEdit_->setObjectName("bandsEdit");
    bandsEdit_->setPlaceholderText(tr("all; e.g. 1-120, 135-218 (from 1)"));
    bandsEdit_->setToolTip(bandsEdit_->placeholderText());
    summary_ = new QLabel(tr("No cube shown"), this);
    summary_->setObjectName("bandSummary");
    summary_->setWordWrap(true);
    leftOut_ = new QTableWidget(0, 3, this);
    leftOut_->setObjectName("bandsLeftOut");
    leftOut_->setHorizontalHeaderLabels({tr("Band"), tr("Wavelength (nm)"), tr("Why")});
    leftOut_->horizontalHeader()->setStretchLastSection(true);
    leftOut_->verticalHeader()->hide();
    leftOut_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    leftOut_->setSelectionMode(QAbstractItemView::NoSelection);

    auto* form = new QFormLayout;
    form->addRow(tr("Leave out (nm)"), excludeNmEdit_);
    form->addRow(tr("Use bands"), bandsEdit_);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(summary_);
    layout->addWidget(leftOut_, 1);

    connect(excludeNmEdit_, &QLineEdit::editingFinished, this, &BandSelectionForm::readEdits);
    connect(bandsEdit_, &QLineEdit::editingFinished, this, &BandSelectionForm::readEdits);
}

void BandSelectionForm::setSelection(const BandSelection& selection) {
    selection_ = selection;
    excludeNmEdit_->setText(QString::fromStdString(nmRangesText(selection.excludeNm)));
    bandsEdit_->setText(QString::fromStdString(bandRangesText(selection.useBands)));
    markInvalid(excludeNmEdit_, {});
    markInvalid(bandsEdit_, {});
    refresh();
}

void BandSelectionForm::setCube(std::shared_ptr<const Cube> cube, std::optional<BandMask> dataBands,
                                const QString& problem) {
    cube_ = std::move(cube);
    dataBands_ = std::move(dataBands);
    dataProblem_ = problem;
    refresh();
}

// Each field on its own: a bad one keeps its last good value (and says why), the other still applies.
void BandSelectionForm::readEdits() {
    BandSelection next = selection_;
    const std::string nmText = excludeNmEdit_->text().trimmed().toStdString();
    try {
        next.excludeNm = nmText.empty() ? std::vector<NmRange>{} : parseNmRanges(nmText);
        markInvalid(excludeNmEdit_, {});
    } catch (const Error& e) {
        markInvalid(excludeNmEdit_, tr("Not used: %1").arg(QString::fromStdString(e.what())));
    }
    const std::string bandsText = bandsEdit_->text().trimmed().toStdString();
    try {
        next.useBands = bandsText.empty() ? std::vector<BandRange>{} : parseBandRanges(bandsText);
        markInvalid(bandsEdit_, {});
    } catch (const Error& e) {
        markInvalid(bandsEdit_, tr("Not used: %1").arg(QString::fromStdString(e.what())));
    }
    if (next == selection_) return;
    selection_ = next;
    refresh();
    emit selectionChanged();
}

QString BandSelectionForm::summary() const {
    return summary_->text();
}

void BandSelectionForm::refresh() {
    leftOut_->setRowCount(0);
    if (!cube_) {
        summary_->setText(tr("No cube shown"));
        return;
    }
    if (!dataBands_) {
        summary_->setText(tr("Cannot classify: %1").arg(dataProblem_));
        return;
    }
    BandMask mask;
    try {
        mask = withSelection(*dataBands_, *cube_, selection_);
    } catch (const Error& e) {
        summary_->setText(tr("Cannot classify: %1").arg(QString::fromStdString(e.what())));
        return;
    }
    summary_->setText(mask.allKept() ? tr("All %1 bands compared").arg(mask.bands())
                                     : tr("%1 of %2 bands compared, %3 left out:")
                                           .arg(mask.keptCount())
                                           .arg(mask.bands())
                                           .arg(mask.bands() - mask.keptCount()));
    const auto& wavelengths = cube_->metadata().wavelengthsNm;
    for (int b = 0; b < mask.bands(); ++b) {
        if (mask.kept(b)) continue;
        const int row = leftOut_->rowCount();
        leftOut_->insertRow(row);
        leftOut_->setItem(row, 0, new QTableWidgetItem(QString::number(b + 1)));
        leftOut_->setItem(row, 1,
                          new QTableWidgetItem(b < static_cast<int>(wavelengths.size())
                                                   ? QString::number(wavelengths[b], 'f', 1)
                                                   : QString()));
        leftOut_->setItem(row, 2, new QTableWidgetItem(reasonText(mask.use(b))));
    }
    leftOut_->resizeColumnsToContents();
}

}  // namespace spectramap::gui
