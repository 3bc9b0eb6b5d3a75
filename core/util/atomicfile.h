#pragma once
// Writes never replace a good file with a broken one. Every output of Spectramap goes through StagedOutput:
// its files are written into a hidden staging folder beside the target (same file system, so the final
// rename is atomic), every write, flush and close is checked, the files are fsynced, and only then renamed
// into place. A run with several outputs (process: GeoPackage, GeoJSON, KML, ...) holds a StagedOutputs:
// then nothing is renamed until every output is complete, so a failing later export leaves all old files.
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace spectramap {

// Writes bytes to path atomically (a StagedOutput). Throws Error naming the file on failure.
void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);

// Writes bytes to file (created or truncated), checking every write, the fsync and the close; a failure
// throws Error naming reportedPath (the file the user asked for, not a temporary one).
void writeWholeFile(const std::filesystem::path& file, std::string_view bytes,
                    const std::filesystem::path& reportedPath);

struct StagingFolder;

// One output: the writer (our own code or a GDAL driver) writes tempPath() and any sidecars beside it
// (.hdr, .aux.xml, .shx, ...), all in the staging folder <dir>/.<name>.partial-<pid>-<n>/ under their final
// names. commit() checks and fsyncs them and renames them into <dir> (sidecars first, the main file last),
// or, while a StagedOutputs is open on this thread, hands them to it. Destruction without commit() removes
// the staging folder, so an aborted write leaves the old output untouched.
class StagedOutput {
  public:
    explicit StagedOutput(std::filesystem::path finalPath);
    ~StagedOutput();
    StagedOutput(const StagedOutput&) = delete;
    StagedOutput& operator=(const StagedOutput&) = delete;

    const std::filesystem::path& tempPath() const { return tempPath_; }
    const std::filesystem::path& finalPath() const { return finalPath_; }
    // Writes bytes to the staged main file (writeWholeFile).
    void write(std::string_view bytes);
    void commit();

  private:
    std::filesystem::path finalPath_;
    std::filesystem::path tempPath_;
    std::unique_ptr<StagingFolder> folder_;
};

// Every output of one run, all or nothing: while it is open, StagedOutput::commit() on this thread only
// completes (checks, fsyncs) its files; commit() here renames all of them into place. Destruction without
// commit() (an error, an exception) removes every staged file, so each old output stays as it was.
class StagedOutputs {
  public:
    StagedOutputs();
    ~StagedOutputs();
    StagedOutputs(const StagedOutputs&) = delete;
    StagedOutputs& operator=(const StagedOutputs&) = delete;

    void commit();
    // The open one of this thread, or nullptr.
    static StagedOutputs* current();
    void adopt(std::unique_ptr<StagingFolder> folder);

  private:
    std::vector<std::unique_ptr<StagingFolder>> folders_;
    StagedOutputs* previous_ = nullptr;
};

}  // namespace spectramap
