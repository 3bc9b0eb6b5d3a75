#pragma once
// Library > Add Class from Pixel: a class of the picked pixel's spectrum (with its provenance, see
// Workspace::pickedPixelClass) under the name, colour and instance label the user gives, added to the library
// as one undoable edit.
#include <QString>

#include <functional>
#include <optional>

#include "addclassdialog.h"

class QMainWindow;

namespace spectramap::gui {

class Workspace;

class ClassFromPixel {
  public:
    using Prompt = std::function<std::optional<NewClassInfo>(const NewClassInfo& suggestion)>;
    using ErrorSink = std::function<void(const QString& title, const QString& message)>;
    // window: the prompt's parent and the status bar.
    ClassFromPixel(Workspace* workspace, QMainWindow* window, ErrorSink errors);

    // Asks `prompt` (AddClassDialog when empty), offering "Class N" in the next palette colour; false when
    // nothing is picked, the prompt was canceled or the library refused the class.
    bool ask(const Prompt& prompt);
    bool add(const NewClassInfo& info);  // false when nothing is picked or the library refused the class

  private:
    bool checkPicked();  // reports "Click a pixel first"

    Workspace* workspace_;
    QMainWindow* window_;
    ErrorSink errors_;
    int lastWindowPx_ = 1;  // the dialog offers the window the user chose last
};

}  // namespace spectramap::gui
