#pragma once
// Crash recovery (see SessionAutosave): the session a crashed workstation left, offered to the user and
// recovered: its flight or cube and frame, its library as edited (modified, undo shows the saved file), its
// classification settings and its processed map, the files read off the GUI thread (FileOpener). The window
// opens and shows what the session names (Routes); the recovered state becomes this process's session.
#include <QString>

#include <functional>
#include <optional>
#include <string>

#include "sessionautosave.h"

class QMainWindow;

namespace spectramap {
struct ProcessResult;
}

namespace spectramap::gui {

class ClassificationPanel;
class FileOpener;
struct SessionFile;
class Workspace;

class SessionRecovery {
  public:
    struct Routes {
        std::function<bool(const QString& path)> openFlight;
        std::function<bool(const QString& path)> openCube;
        std::function<bool(int frameId)> showFrame;  // of the open flight; true when shown (or none is open)
        std::function<void(const ProcessResult& result)> showMap;  // the Workspace has it already
    };
    // window: the dialogs' parent and the status bar; errors go through the opener's error sink.
    SessionRecovery(Workspace* workspace, FileOpener* opener, ClassificationPanel* panel,
                    SessionAutosave* autosave, QMainWindow* window, Routes routes);

    static std::optional<RecoverableSession> find();  // in SessionAutosave::defaultRoot()
    // false when a part failed (reported); the rest is still recovered and the session discarded.
    bool recover(const RecoverableSession& session);
    // Asks whether to recover the session found (a declined one is discarded); true when it was recovered.
    bool offer();

  private:
    bool recoverLibrary(const QString& autosaved, const SessionFile& file);
    bool recoverMap(const QString& mapFile, const std::string& classifierId);

    Workspace* workspace_;
    FileOpener* opener_;
    ClassificationPanel* panel_;
    SessionAutosave* autosave_;
    QMainWindow* window_;
    Routes routes_;
};

}  // namespace spectramap::gui
