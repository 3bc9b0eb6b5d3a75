#pragma once
// The library dock: the classes with colour swatches and label paths; rename in place (double-click),
// recolour, change the label path, delete, import and export. Every edit goes through the LibraryDocument,
// so it can be undone.
#include <QWidget>

class QListWidget;
class QListWidgetItem;
class QToolButton;

namespace spectramap::gui {

class LibraryDocument;

class LibraryPanel : public QWidget {
    Q_OBJECT
  public:
    LibraryPanel(LibraryDocument* document, QWidget* parent = nullptr);

    QListWidget* list() const { return list_; }
    int selectedClassId() const;  // 0: none
    bool selectClass(int classId);

    // The edits behind the buttons (asking with dialogs where they need an answer).
    void recolourSelected();
    void editLabelOfSelected();
    void deleteSelected();

  signals:
    void importRequested();
    void exportRequested();
    void editFailed(const QString& message);

  private:
    void refresh();
    void itemEdited(QListWidgetItem* item);
    void updateButtons();

    LibraryDocument* document_;
    QListWidget* list_ = nullptr;
    QToolButton* colourButton_ = nullptr;
    QToolButton* labelButton_ = nullptr;
    QToolButton* deleteButton_ = nullptr;
    bool refreshing_ = false;
};

}  // namespace spectramap::gui
