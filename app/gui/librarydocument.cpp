#include "librarydocument.h"

#include <QUndoCommand>
#include <QUndoStack>

#include "spectral/import/libraryimport.h"
#include "util/error.h"

namespace spectramap::gui {

namespace {

class LibraryEdit : public QUndoCommand {
  public:
    LibraryEdit(LibraryDocument* document, SpectralLibrary before, SpectralLibrary after, const QString& text)
        : QUndoCommand(text), document_(document), before_(std::move(before)), after_(std::move(after)) {}
    void undo() override { document_->apply(before_); }
    void redo() override { document_->apply(after_); }

  private:
    LibraryDocument* document_;
    SpectralLibrary before_;
    SpectralLibrary after_;
};

std::string trimmedName(const QString& name) {
    const std::string text = name.trimmed().toStdString();
    if (text.empty()) throw Error("a class name cannot be empty");
    return text;
}

}  // namespace

LibraryDocument::LibraryDocument(QObject* parent) : QObject(parent), undoStack_(new QUndoStack(this)) {
    connect(undoStack_, &QUndoStack::cleanChanged, this,
            [this](bool clean) { emit modifiedChanged(!clean); });
}

bool LibraryDocument::isModified() const {
    return !undoStack_->isClean();
}

void LibraryDocument::reset(SpectralLibrary library, const QString& path) {
    library_ = std::move(library);
    path_ = path;
    undoStack_->clear();  // also clean
    emit changed();
    emit modifiedChanged(false);
}

void LibraryDocument::resetRecovered(SpectralLibrary onDisk, SpectralLibrary recovered, const QString& path) {
    reset(std::move(onDisk), path);
    if (!(recovered == library_)) push(std::move(recovered), tr("Recovered changes"));
}

void LibraryDocument::markSaved(const QString& path) {
    path_ = path;
    undoStack_->setClean();
}

void LibraryDocument::apply(const SpectralLibrary& library) {
    library_ = library;
    emit changed();
}

void LibraryDocument::push(SpectralLibrary after, const QString& description) {
    undoStack_->push(new LibraryEdit(this, library_, std::move(after), description));  // redo() applies it
}

SpectralClass& LibraryDocument::classOrThrow(SpectralLibrary& library, int classId) {
    SpectralClass* cls = library.findById(classId);
    if (!cls) throw Error("the library has no class with id " + std::to_string(classId));
    return *cls;
}

void LibraryDocument::addClass(SpectralClass cls, const QString& description) {
    SpectralLibrary after = library_;
    after.addClass(std::move(cls));
    push(std::move(after), description);
}

void LibraryDocument::rename(int classId, const QString& name) {
    SpectralLibrary after = library_;
    const std::string newName = trimmedName(name);
    const SpectralClass* other = after.findByName(newName);
    if (other && other->id != classId)
        throw Error("the library already has a class named \"" + newName + "\"");
    SpectralClass& cls = classOrThrow(after, classId);
    if (cls.name == newName) return;
    const QString old = QString::fromStdString(cls.name);
    cls.name = newName;
    push(std::move(after), tr("Rename \"%1\" to \"%2\"").arg(old, QString::fromStdString(newName)));
}

void LibraryDocument::recolour(int classId, Rgb8 colour) {
    SpectralLibrary after = library_;
    SpectralClass& cls = classOrThrow(after, classId);
    if (cls.colour == colour) return;
    cls.colour = colour;
    push(std::move(after), tr("Recolour \"%1\"").arg(QString::fromStdString(cls.name)));
}

void LibraryDocument::setInstanceLabel(int classId, const QString& instanceLabel) {
    SpectralLibrary after = library_;
    SpectralClass& cls = classOrThrow(after, classId);
    const std::string label = instanceLabel.trimmed().toStdString();
    if (cls.instanceLabel == label) return;
    cls.instanceLabel = label;
    push(std::move(after), tr("Change the label path of \"%1\"").arg(QString::fromStdString(cls.name)));
}

void LibraryDocument::removeClass(int classId) {
    SpectralLibrary after = library_;
    const QString name = QString::fromStdString(classOrThrow(after, classId).name);
    after.removeClass(classId);
    push(std::move(after), tr("Delete \"%1\"").arg(name));
}

int LibraryDocument::addImported(const SpectralLibrary& imported, const QString& fileName) {
    SpectralLibrary after = library_;
    const int added = mergeClasses(after, imported);
    if (added > 0) push(std::move(after), tr("Import %n class(es) from %1", nullptr, added).arg(fileName));
    return added;
}

}  // namespace spectramap::gui
