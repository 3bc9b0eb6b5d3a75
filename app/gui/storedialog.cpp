#include "storedialog.h"

#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>

#include "store/storeconnection.h"

namespace spectramap::gui {

namespace {
constexpr const char* kStoreSetting = "teamMap/store";
}

StoreDialog::StoreDialog(Purpose purpose, const QString& flightId, const QString& name, QWidget* parent)
    : QDialog(parent), purpose_(purpose) {
    setWindowTitle(purpose == Purpose::Open ? tr("Open Team Map") : tr("Publish Flight"));
    auto* form = new QFormLayout(this);
    store_ = new QLineEdit(QSettings().value(kStoreSetting).toString(), this);
    store_->setObjectName("storeEdit");
    store_->setPlaceholderText(tr("team.gpkg or PG:service=team"));
    store_->setMinimumWidth(360);
    auto* browse = new QPushButton(tr("&Browse..."), this);
    auto* row = new QHBoxLayout;
    row->addWidget(store_);
    row->addWidget(browse);
    auto* storeLabel = new QLabel(tr("&Store:"), this);
    storeLabel->setBuddy(store_);
    form->addRow(storeLabel, row);
    auto* hint = new QLabel(tr("A GeoPackage file, or a PostGIS database as PG:service=NAME or "
                               "PG:dbname=... host=...; put the password in the service or password file, "
                               "not here."),
                            this);
    hint->setWordWrap(true);
    form->addRow(hint);
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString filter = tr("GeoPackage (*.gpkg)");
        // A publish may create the store; opening reads one that exists.
        const QString path =
            purpose_ == Purpose::Publish
                ? QFileDialog::getSaveFileName(this, tr("Team map store"), store_->text(), filter, nullptr,
                                               QFileDialog::DontConfirmOverwrite)
                : QFileDialog::getOpenFileName(this, tr("Team map store"), store_->text(), filter);
        if (!path.isEmpty()) store_->setText(path);
    });
    if (purpose == Purpose::Publish) {
        flightId_ = new QLineEdit(flightId, this);
        flightId_->setObjectName("flightIdEdit");
        name_ = new QLineEdit(name, this);
        name_->setObjectName("flightNameEdit");
        auto* idLabel = new QLabel(tr("Flight &id:"), this);
        idLabel->setBuddy(flightId_);
        auto* nameLabel = new QLabel(tr("&Name:"), this);
        nameLabel->setBuddy(name_);
        form->addRow(idLabel, flightId_);
        form->addRow(nameLabel, name_);
    }
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(purpose == Purpose::Open ? tr("&Open") : tr("&Publish"));
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    form->addRow(buttons);
}

QString StoreDialog::store() const {
    return store_->text().trimmed();
}

QString StoreDialog::flightId() const {
    return flightId_ ? flightId_->text().trimmed() : QString();
}

QString StoreDialog::flightName() const {
    return name_ ? name_->text().trimmed() : QString();
}

void StoreDialog::accept() {
    const std::string text = store().toStdString();
    if (!text.empty() && redactPassword(text) == text) QSettings().setValue(kStoreSetting, store());
    QDialog::accept();
}

}  // namespace spectramap::gui
