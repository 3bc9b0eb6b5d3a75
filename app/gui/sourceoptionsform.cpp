#include "sourceoptionsform.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleValidator>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QIntValidator>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>

#include "plugintexts.h"

namespace spectramap::gui {

namespace {

QString rowLabel(const SourceOptionInfo& option) {
    QString text = QString::fromStdString(option.key);
    if (!option.unit.empty()) text += QStringLiteral(" (%1)").arg(QString::fromStdString(option.unit));
    return text + ':';
}

bool isTrue(const std::optional<std::string>& text) {
    return text && (*text == "true" || *text == "1" || *text == "yes");
}

}  // namespace

SourceOptionsForm::SourceOptionsForm(QWidget* parent) : QWidget(parent) {
    form_ = new QFormLayout(this);
    form_->setContentsMargins(0, 0, 0, 0);
}

void SourceOptionsForm::setDeclaration(const std::vector<SourceOptionInfo>& declared) {
    while (form_->rowCount() > 0) form_->removeRow(0);
    fields_.clear();
    for (const SourceOptionInfo& option : declared) {
        Field field;
        field.key = option.key;
        const QString description = sourceOptionDescription(option);
        using Type = SourceOptionInfo::Type;
        if (option.type == Type::Choice) {
            auto* combo = new QComboBox(this);
            for (const std::string& value : option.allowedValues)
                combo->addItem(QString::fromStdString(value));
            if (option.defaultValue) combo->setCurrentText(QString::fromStdString(*option.defaultValue));
            field.widget = combo;
            field.value = [combo] { return combo->currentText().toStdString(); };
            field.setValue = [combo](const std::string& value) {
                const int index = combo->findText(QString::fromStdString(value));
                if (index >= 0) combo->setCurrentIndex(index);
            };
            connect(combo, &QComboBox::currentIndexChanged, this, &SourceOptionsForm::edited);
            form_->addRow(rowLabel(option), combo);
        } else if (option.type == Type::Boolean) {
            auto* check = new QCheckBox(this);
            check->setChecked(isTrue(option.defaultValue));
            field.widget = check;
            field.value = [check] { return std::string(check->isChecked() ? "true" : "false"); };
            field.setValue = [check](const std::string& value) { check->setChecked(isTrue(value)); };
            connect(check, &QCheckBox::toggled, this, &SourceOptionsForm::edited);
            form_->addRow(rowLabel(option), check);
        } else {
            auto* edit = new QLineEdit(this);
            if (option.defaultValue)
                edit->setText(QString::fromStdString(*option.defaultValue));
            else
                edit->setPlaceholderText(tr("not set"));
            if (option.type == Type::Number) {
                // The plugin reads numbers with a point in any language.
                auto* validator = new QDoubleValidator(edit);
                validator->setLocale(QLocale::c());
                edit->setValidator(validator);
            }
            if (option.type == Type::Integer) edit->setValidator(new QIntValidator(edit));
            field.widget = edit;
            field.value = [edit] { return edit->text().trimmed().toStdString(); };
            field.setValue = [edit](const std::string& value) {
                edit->setText(QString::fromStdString(value));
            };
            connect(edit, &QLineEdit::textChanged, this, &SourceOptionsForm::edited);
            if (isFileSystemOption(option)) {
                auto* browse = new QPushButton(tr("Browse..."), this);
                browse->setObjectName(QString::fromStdString("sourceOptionBrowse:" + option.key));
                auto* row = new QHBoxLayout;
                row->addWidget(edit);
                row->addWidget(browse);
                const QString title = QString::fromStdString(option.key);
                const bool folder = option.type == Type::Folder;
                browse->setToolTip(folder ? tr("Choose a folder") : tr("Choose a file"));
                connect(browse, &QPushButton::clicked, this, [this, edit, title, folder] {
                    const QString path = folder ? QFileDialog::getExistingDirectory(this, title, edit->text())
                                                : QFileDialog::getOpenFileName(this, title, edit->text());
                    if (!path.isEmpty()) edit->setText(path);
                });
                form_->addRow(rowLabel(option), row);
            } else {
                form_->addRow(rowLabel(option), edit);
            }
        }
        field.widget->setToolTip(description);
        field.widget->setObjectName(QString::fromStdString("sourceOption:" + option.key));
        fields_.push_back(std::move(field));
    }
}

QWidget* SourceOptionsForm::field(const std::string& key) const {
    for (const Field& f : fields_)
        if (f.key == key) return f.widget;
    return nullptr;
}

void SourceOptionsForm::setValues(const SourceOptions& values) {
    for (const Field& f : fields_)
        if (const auto it = values.find(f.key); it != values.end()) f.setValue(it->second);
}

SourceOptions SourceOptionsForm::values() const {
    SourceOptions values;
    for (const Field& f : fields_) {
        const std::string value = f.value();
        if (!value.empty()) values[f.key] = value;
    }
    return values;
}

}  // namespace spectramap::gui
