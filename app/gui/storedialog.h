#pragma once
// Which team map store to open or publish into: a GeoPackage (typed, or picked with Browse...) or a PostGIS
// connection (PG:service=NAME or PG:dbname=... host=...; the password belongs in the service or password
// file). For a publish also the flight's id and name. The last store without a password is remembered.
#include <QDialog>

class QLineEdit;

namespace spectramap::gui {

class StoreDialog : public QDialog {
    Q_OBJECT
  public:
    enum class Purpose { Open, Publish };
    // flightId, name: a publish's defaults.
    StoreDialog(Purpose purpose, const QString& flightId, const QString& name, QWidget* parent = nullptr);

    QString store() const;
    QString flightId() const;
    QString flightName() const;
    QLineEdit* storeEdit() const { return store_; }

    void accept() override;  // remembers the store (unless it holds a password)

  private:
    Purpose purpose_;
    QLineEdit* store_;
    QLineEdit* flightId_ = nullptr;
    QLineEdit* name_ = nullptr;
};

}  // namespace spectramap::gui
