#include "util/stagingregistry.h"

#include <fcntl.h>
#include <pthread.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cstring>
#include <ctime>
#include <string>

namespace fs = std::filesystem;

namespace spectramap {

namespace {

// Fixed storage: a signal handler may read it at any moment, so nothing here is allocated or freed.
constexpr int kSlots = 64;
enum SlotState : int { kFree = 0, kFilling = 1, kReady = 2 };
std::atomic<int> slotState[kSlots];
char slotPath[kSlots][PATH_MAX];
std::atomic<int> commitsInProgress{0};

// Removes the files of a staging folder (it holds files only), then the folder; only system calls, as a
// signal handler needs.
void removeFolderRaw(const char* path) noexcept {
    const int fd = ::open(path, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd >= 0) {
        alignas(8) char buffer[4096];
        for (;;) {
            const long n = ::syscall(SYS_getdents64, fd, buffer, sizeof buffer);
            if (n <= 0) break;
            for (long offset = 0; offset < n;) {
                struct Entry {
                    ino64_t inode;
                    off64_t next;
                    unsigned short length;
                    unsigned char type;
                    char name[1];
                };
                const auto* entry = reinterpret_cast<const Entry*>(buffer + offset);
                const char* name = entry->name;
                if (!(name[0] == '.' && (name[1] == 0 || (name[1] == '.' && name[2] == 0))))
                    ::unlinkat(fd, name, 0);
                offset += entry->length;
            }
        }
        ::close(fd);
    }
    ::rmdir(path);
}

void waitForCommits() noexcept {
    // Renames take microseconds; a bound keeps a stuck file system from holding the process forever.
    const timespec pause{0, 1000000};
    for (int i = 0; i < 10000 && commitsInProgress.load() > 0; ++i) ::nanosleep(&pause, nullptr);
}

sigset_t runEndingSet() {
    sigset_t set;
    sigemptyset(&set);
    for (int s : kRunEndingSignals) sigaddset(&set, s);
    return set;
}

bool registeredHere(const std::string& path) {
    for (int i = 0; i < kSlots; ++i)
        if (slotState[i].load() == kReady && path == slotPath[i]) return true;
    return false;
}

bool processRuns(long pid) {
    if (pid <= 0) return true;  // not ours to judge
    return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH;
}

}  // namespace

int registerStagingFolder(const fs::path& folder) {
    const std::string text = folder.string();
    if (text.size() >= PATH_MAX) return -1;
    for (int i = 0; i < kSlots; ++i) {
        int expected = kFree;
        if (!slotState[i].compare_exchange_strong(expected, kFilling)) continue;
        std::memcpy(slotPath[i], text.c_str(), text.size() + 1);
        slotState[i].store(kReady);
        return i;
    }
    return -1;
}

void unregisterStagingFolder(int slot) {
    if (slot >= 0 && slot < kSlots) slotState[slot].store(kFree);
}

void removeStagingFoldersNow() noexcept {
    for (int i = 0; i < kSlots; ++i)
        if (slotState[i].load() == kReady) removeFolderRaw(slotPath[i]);
}

CommitInProgress::CommitInProgress() {
    const sigset_t set = runEndingSet();
    pthread_sigmask(SIG_BLOCK, &set, &previous_);
    ++commitsInProgress;
}

CommitInProgress::~CommitInProgress() {
    --commitsInProgress;
    pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
}

bool isPartialName(const std::string& name, long* pid) {
    // .NAME.partial-PID-N, then nothing (a staging folder) or .EXT (a partial file of older versions).
    if (name.size() < 2 || name[0] != '.') return false;
    const auto at = name.rfind(".partial-");
    if (at == std::string::npos || at == 0) return false;
    std::size_t i = at + 9;
    const std::size_t pidStart = i;
    while (i < name.size() && std::isdigit(static_cast<unsigned char>(name[i]))) ++i;
    if (i == pidStart || i >= name.size() || name[i] != '-') return false;
    const std::string pidText = name.substr(pidStart, i - pidStart);
    const std::size_t counterStart = ++i;
    while (i < name.size() && std::isdigit(static_cast<unsigned char>(name[i]))) ++i;
    if (i == counterStart || (i < name.size() && name[i] != '.')) return false;
    if (pid) *pid = pidText.size() < 10 ? std::stol(pidText) : -1;
    return true;
}

fs::path userPathOf(const fs::path& file) {
    const fs::path folder = file.parent_path();
    if (!isPartialName(folder.filename().string())) return file;
    return folder.parent_path() / file.filename();
}

void removeStalePartialFiles(const fs::path& folder) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(folder, ec)) {
        long pid = 0;
        if (!isPartialName(entry.path().filename().string(), &pid)) continue;
        // Our own pid: a file of this process, or of a dead one whose pid we were given (after an exec).
        if (pid == ::getpid() ? registeredHere(entry.path().string()) : processRuns(pid)) continue;
        std::error_code removeError;
        fs::remove_all(entry.path(), removeError);  // best effort: another run may be removing it too
    }
}

extern "C" void removeStagedOutputsAndDie(int signal) {
    waitForCommits();
    removeStagingFoldersNow();
    ::signal(signal, SIG_DFL);
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, signal);
    pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
    ::raise(signal);
}

void installStagedOutputCleanupOnSignals() {
    for (int s : kRunEndingSignals) {
        struct sigaction current {};
        // A signal ignored when the program started (nohup, a background job) stays ignored.
        if (::sigaction(s, nullptr, &current) == 0 && current.sa_handler == SIG_IGN) continue;
        struct sigaction action {};
        action.sa_handler = removeStagedOutputsAndDie;
        sigemptyset(&action.sa_mask);
        ::sigaction(s, &action, nullptr);
    }
    ::signal(SIGXFSZ, SIG_IGN);
}

}  // namespace spectramap
