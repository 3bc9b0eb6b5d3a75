#pragma once
// The spectral library being edited, with undo/redo for every edit (QUndoStack). Each edit stores the library
// before and after (libraries are small), so undo restores exactly what was there, ids included. "Modified"
// is the undo stack's clean state: saving marks it clean, and undoing back to the saved state is unmodified.
#include <QObject>
#include <QString>

#include "spectral/spectrallibrary.h"

class QUndoStack;

namespace spectramap::gui {

class LibraryDocument : public QObject {
    Q_OBJECT
  public:
    explicit LibraryDocument(QObject* parent = nullptr);

    const SpectralLibrary& library() const { return library_; }
    QUndoStack* undoStack() const { return undoStack_; }
    bool isModified() const;
    QString path() const { return path_; }

    // Replaces the library without undo history (open, new); `path` is where it lives ("" for none).
    void reset(SpectralLibrary library, const QString& path);
    void markSaved(const QString& path);
    // A recovered library: the saved file's version (`onDisk`) as the clean state, the recovered one on top
    // as one undoable edit, so the document is modified and undo shows what the file holds.
    void resetRecovered(SpectralLibrary onDisk, SpectralLibrary recovered, const QString& path);

    // Edits; each throws Error (library unchanged, nothing pushed) when the library refuses it.
    void addClass(SpectralClass cls, const QString& description);
    void rename(int classId, const QString& name);
    void recolour(int classId, Rgb8 colour);
    void setInstanceLabel(int classId, const QString& instanceLabel);
    void removeClass(int classId);
    // Adds every class of `imported` (names made unique); returns how many.
    int addImported(const SpectralLibrary& imported, const QString& fileName);

    // Used by the undo commands.
    void apply(const SpectralLibrary& library);

  signals:
    void changed();  // after every edit, undo, redo and reset
    void modifiedChanged(bool modified);

  private:
    void push(SpectralLibrary after, const QString& description);
    SpectralClass& classOrThrow(SpectralLibrary& library, int classId);

    SpectralLibrary library_;
    QUndoStack* undoStack_ = nullptr;
    QString path_;
};

}  // namespace spectramap::gui
