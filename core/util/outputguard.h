#pragma once
// Refuses a run whose output would overwrite one of its inputs (the flight file, a cube, a library, a truth
// raster): by name, through a symbolic link or as a hard link (same device and inode), before any work.
#include <filesystem>
#include <string>
#include <vector>

namespace spectramap {

struct RunFile {
    std::filesystem::path path;
    std::string role;  // what it is to the run, for the message: "the flight file", "--geojson"
};

class RunFiles {
  public:
    // An input with the files that come with it: an ENVI header's data file and the other way round, a
    // GeoTIFF's .aux.xml.
    void addInput(const std::filesystem::path& path, const std::string& role);
    // An output file, and the sidecars its writer may add (raster: the .hdr of an ENVI file, else the
    // .aux.xml).
    void addOutput(const std::filesystem::path& path, const std::string& role, bool raster = false);
    // The files of an ESRI Shapefile export into folder.
    void addShapefileOutput(const std::filesystem::path& folder, const std::string& role);
    // Throws Error naming both files when an output is an input or two outputs are the same file.
    void refuseOverlaps() const;

  private:
    std::vector<RunFile> inputs_, outputs_;
};

}  // namespace spectramap
