#include "util/atomicfile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <mutex>
#include <set>

#include "util/error.h"
#include "util/stagingregistry.h"

namespace fs = std::filesystem;

namespace spectramap {

namespace {

std::string uniqueTag() {
    static std::atomic<unsigned> counter{0};
    return std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

std::string systemError(const std::string& what) {
    return what + ": " + std::strerror(errno);
}

void fsyncFile(const fs::path& file, int openFlags, const fs::path& reportedPath) {
    const int fd = ::open(file.c_str(), openFlags | O_CLOEXEC);
    if (fd < 0) throwFileError(reportedPath, systemError("cannot reopen the written file"));
    // fsync reports the write errors a file system defers (ENOSPC on delayed allocation, EIO).
    if (::fsync(fd) != 0 && errno != EINVAL) {
        const std::string problem = systemError("write failed");
        ::close(fd);
        throwFileError(reportedPath, problem);
    }
    if (::close(fd) != 0) throwFileError(reportedPath, systemError("write failed"));
}

// Once per folder and process: partial files of dead runs go when a new run writes there.
void removeStaleOnce(const fs::path& dir) {
    static std::mutex mutex;
    static std::set<std::string> done;
    static pid_t donePid = 0;
    std::lock_guard lock(mutex);
    if (donePid != ::getpid()) {  // a forked child is a new run
        done.clear();
        donePid = ::getpid();
    }
    std::error_code ec;
    const std::string key = fs::weakly_canonical(dir, ec).string();
    if (done.insert(key).second) removeStalePartialFiles(dir);
}

thread_local StagedOutputs* currentRun = nullptr;

}  // namespace

// A staging folder and what it becomes: its files move into the target's folder on rename.
struct StagingFolder {
    fs::path dir;
    fs::path target;
    int slot = -1;
    bool renamed = false;

    ~StagingFolder() {
        if (!renamed) {
            std::error_code ec;
            fs::remove_all(dir, ec);
        }
        unregisterStagingFolder(slot);
    }

    std::vector<fs::path> files() const {
        std::vector<fs::path> out;
        std::error_code ec;
        for (const auto& entry : fs::directory_iterator(dir, ec)) out.push_back(entry.path());
        return out;
    }

    // Checks that the main file is there and makes every file durable before anything is renamed.
    void complete() const {
        bool main = false;
        for (const fs::path& file : files()) {
            main |= file.filename() == target.filename();
            fsyncFile(file, O_RDONLY, target);
        }
        if (!main) throwFileError(target, "nothing was written");
    }

    void renameIntoPlace() {
        const fs::path parent = target.parent_path().empty() ? fs::path(".") : target.parent_path();
        const auto staged = files();
        // Sidecars first, the main file last: a reader that sees the new main file sees a complete set.
        for (int pass = 0; pass < 2; ++pass)
            for (const fs::path& file : staged) {
                if ((file.filename() == target.filename()) != (pass == 1)) continue;
                if (::rename(file.c_str(), (parent / file.filename()).c_str()) != 0)
                    throwFileError(parent / file.filename(),
                                   systemError("cannot move the finished file into place"));
            }
        renamed = true;
        ::rmdir(dir.c_str());
        fsyncFile(parent, O_RDONLY | O_DIRECTORY, target);  // the renames themselves
    }
};

void writeWholeFile(const fs::path& file, std::string_view bytes, const fs::path& reportedPath) {
    const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throwFileError(reportedPath, systemError("cannot write"));
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const std::string problem = n < 0 ? systemError("write failed") : "write failed: no progress";
            ::close(fd);
            throwFileError(reportedPath, problem);
        }
        done += static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0) {
        const std::string problem = systemError("write failed");
        ::close(fd);
        throwFileError(reportedPath, problem);
    }
    if (::close(fd) != 0) throwFileError(reportedPath, systemError("write failed"));
}

void writeFileAtomically(const fs::path& path, std::string_view bytes) {
    StagedOutput staged(path);
    staged.write(bytes);
    staged.commit();
}

StagedOutput::StagedOutput(fs::path finalPath) : finalPath_(std::move(finalPath)) {
    const fs::path dir = finalPath_.has_parent_path() ? finalPath_.parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        throwFileError(finalPath_, fs::exists(dir, ec)
                                       ? "the output folder " + dir.string() + " is not a folder"
                                       : "the output folder does not exist");
    if (finalPath_.filename().empty() || fs::is_directory(finalPath_, ec))
        throwFileError(finalPath_, "is a folder, not a file name");
    removeStaleOnce(dir);
    auto folder = std::make_unique<StagingFolder>();
    folder->target = finalPath_;
    folder->dir = dir / ("." + finalPath_.filename().string() + ".partial-" + uniqueTag());
    // Creating it also probes the folder, so that a read-only or foreign folder is reported for the file the
    // user named rather than as a library's complaint about a temporary one.
    if (::mkdir(folder->dir.c_str(), 0755) != 0)
        throwFileError(finalPath_, systemError("cannot write in the output folder " + dir.string()));
    folder->slot = registerStagingFolder(folder->dir);
    tempPath_ = folder->dir / finalPath_.filename();
    folder_ = std::move(folder);
}

StagedOutput::~StagedOutput() = default;

void StagedOutput::write(std::string_view bytes) {
    writeWholeFile(tempPath_, bytes, finalPath_);
}

void StagedOutput::commit() {
    if (!folder_) throwFileError(finalPath_, "committed twice");
    folder_->complete();
    if (StagedOutputs* run = StagedOutputs::current()) {
        run->adopt(std::move(folder_));
        return;
    }
    const CommitInProgress guard;
    folder_->renameIntoPlace();
    folder_.reset();
}

StagedOutputs::StagedOutputs() : previous_(currentRun) {
    currentRun = this;
}

StagedOutputs::~StagedOutputs() {
    currentRun = previous_;
    folders_.clear();  // removes whatever was not committed
}

StagedOutputs* StagedOutputs::current() {
    return currentRun;
}

void StagedOutputs::adopt(std::unique_ptr<StagingFolder> folder) {
    folders_.push_back(std::move(folder));
}

void StagedOutputs::commit() {
    if (currentRun == this) currentRun = previous_;  // from here on, writes go straight into place
    const CommitInProgress guard;
    for (auto& folder : folders_) folder->renameIntoPlace();
    folders_.clear();
}

}  // namespace spectramap
