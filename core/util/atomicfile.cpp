#include "util/atomicfile.h"

#include <fcntl.h>
#include <unistd.h>
#include <QSaveFile>
#include <QString>
#include <atomic>
#include <cerrno>
#include <cstring>

#include "util/error.h"

namespace fs = std::filesystem;

namespace spectramap {

void writeFileAtomically(const fs::path& path, std::string_view bytes) {
    QSaveFile file(QString::fromStdString(path.string()));
    if (!file.open(QIODevice::WriteOnly))
        throwFileError(path, "cannot write: " + file.errorString().toStdString());
    if (file.write(bytes.data(), static_cast<qint64>(bytes.size())) != static_cast<qint64>(bytes.size()))
        throwFileError(path, "write failed: " + file.errorString().toStdString());
    if (!file.commit()) throwFileError(path, "could not be saved: " + file.errorString().toStdString());
}

namespace {
std::string uniqueTag() {
    static std::atomic<unsigned> counter{0};
    return std::to_string(::getpid()) + "-" + std::to_string(counter++);
}
}  // namespace

StagedOutput::StagedOutput(fs::path finalPath) : finalPath_(std::move(finalPath)) {
    const fs::path dir = finalPath_.has_parent_path() ? finalPath_.parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        throwFileError(finalPath_, fs::exists(dir, ec)
                                       ? "the output folder " + dir.string() + " is not a folder"
                                       : "the output folder does not exist");
    tempPath_ = dir / ("." + finalPath_.stem().string() + ".partial-" + uniqueTag() +
                       finalPath_.extension().string());
    // Probe the folder now, so that a read-only or foreign folder is reported for the file the user named
    // rather than as a library's complaint about the temporary one.
    const int fd = ::open(tempPath_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0)
        throwFileError(finalPath_,
                       "cannot write in the output folder " + dir.string() + ": " + std::strerror(errno));
    ::close(fd);
    ::unlink(tempPath_.c_str());
}

std::vector<fs::path> StagedOutput::stagedFiles() const {
    std::vector<fs::path> files;
    const std::string tempStem = tempPath_.stem().string();
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(tempPath_.parent_path(), ec)) {
        const std::string name = entry.path().filename().string();
        if (name.rfind(tempStem, 0) == 0) files.push_back(entry.path());
    }
    return files;
}

void StagedOutput::commit() {
    const std::string tempStem = tempPath_.stem().string();
    const std::string finalStem = finalPath_.stem().string();
    const auto files = stagedFiles();
    if (files.empty()) throwFileError(finalPath_, "nothing was written");
    // Sidecars first, the main file last: a reader that sees the main file sees a complete set.
    for (int pass = 0; pass < 2; ++pass) {
        for (const auto& staged : files) {
            const bool isMain = staged == tempPath_;
            if ((pass == 0) == isMain) continue;
            const std::string rest = staged.filename().string().substr(tempStem.size());
            const fs::path target = finalPath_.parent_path() / (finalStem + rest);
            std::error_code ec;
            fs::rename(staged, target, ec);
            if (ec) throwFileError(target, "cannot move the finished file into place: " + ec.message());
        }
    }
    committed_ = true;
}

StagedOutput::~StagedOutput() {
    if (committed_) return;
    for (const auto& staged : stagedFiles()) {
        std::error_code ec;
        fs::remove(staged, ec);
    }
}

}  // namespace spectramap
