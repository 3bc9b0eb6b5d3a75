#pragma once
// The library's files: new, open, save (as), import, export, and asking to save unsaved changes. Opening
// and importing read off the GUI thread (FileOpener); the library itself is the Workspace's document.
#include <QObject>
#include <QString>

#include <functional>

class QWidget;

namespace spectramap::gui {

class FileOpener;
class LibraryDocument;
class Workspace;

class LibraryFiles : public QObject {
    Q_OBJECT
  public:
    using ErrorSink = std::function<void(const QString& title, const QString& message)>;
    LibraryFiles(Workspace* workspace, FileOpener* opener, QWidget* window, ErrorSink errors,
                 std::function<bool()> dialogsEnabled);

    bool newLibrary();  // asks to save the current one first
    bool open(const QString& path);
    bool save(const QString& path);  // the path becomes the library's file
    bool importFile(const QString& path);
    bool exportTo(const QString& path);  // JSON, or .sli on the shown cube's bands
    bool saveWithDialog(bool askForPath);
    void importWithDialog();
    void exportWithDialog();
    bool maybeSave();  // false when the user cancels
    // Whether to open a flight's own library in place of the current one (saved or let go first).
    bool offerFlightLibrary(const QString& flightLibrary);

  signals:
    void statusMessage(const QString& text);
    void fileUsed(const QString& path);  // for the recent files

  private:
    LibraryDocument* document() const;

    Workspace* workspace_;
    FileOpener* opener_;
    QWidget* window_;
    ErrorSink errors_;
    std::function<bool()> dialogsEnabled_;
};

}  // namespace spectramap::gui
