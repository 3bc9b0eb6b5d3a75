#pragma once
// The staging folders of this process (see atomicfile.h), kept where a signal handler can reach them without
// allocating or locking, so that an interrupted run (Ctrl-C, kill, a closed terminal) removes its own
// partial files; and the removal of those of processes that died without a chance to (kill -9, a crash).
#include <csignal>
#include <filesystem>

namespace spectramap {

// The signals that end a process by default and that a run ends safely on: hang-up (the terminal went),
// Ctrl-C, kill, and a write to a closed pipe or terminal.
inline constexpr int kRunEndingSignals[] = {SIGHUP, SIGINT, SIGTERM, SIGPIPE};

// A slot for the folder (-1 when all are taken: then only the destructors and the next run clean up).
int registerStagingFolder(const std::filesystem::path& folder);
void unregisterStagingFolder(int slot);
// Removes every registered staging folder with its files. Async-signal-safe.
void removeStagingFoldersNow() noexcept;

// Held while staged files are renamed into place: the run-ending signals are blocked on this thread, and a
// handler running on another thread waits for the renames to finish, so a run ends either before any
// output was replaced or after all were.
class CommitInProgress {
  public:
    CommitInProgress();
    ~CommitInProgress();
    CommitInProgress(const CommitInProgress&) = delete;
    CommitInProgress& operator=(const CommitInProgress&) = delete;

  private:
    sigset_t previous_;
};

// Removes, in folder, the staging folders and partial files (.NAME.partial-PID-N...) whose process no longer
// runs. Done by the first staged output of a process in each folder.
void removeStalePartialFiles(const std::filesystem::path& folder);
// True for a name this process family gives staged files; pid receives the writer's process id.
bool isPartialName(const std::string& name, long* pid = nullptr);
// The file the user named for a file in a staging folder (messages name that one); others as they are.
std::filesystem::path userPathOf(const std::filesystem::path& file);

// For programs: HUP, INT, TERM and PIPE remove this process's staged files and then end it by the same
// signal (the exit status a shell expects); XFSZ is ignored, so a file size limit becomes a write error
// (EFBIG) that the writer reports instead of a silent kill.
void installStagedOutputCleanupOnSignals();
// The handler the function above installs (for programs that install their own and chain to it).
extern "C" void removeStagedOutputsAndDie(int signal);

}  // namespace spectramap
