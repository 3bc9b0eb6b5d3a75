#pragma once
// The session frames of a flight (source/sessionframes.h) read through the camera's source plugin: the
// session is opened once as the plugin's seekable source and each frame is sought and read.
#include <memory>
#include <string>

#include "source/framesource.h"
#include "source/sessionframes.h"
#include "source/sourcerequest.h"

namespace spectramap {

class PluginRegistry;

inline constexpr const char* kSessionSourcePluginId = "sources.cuvis";

class PluginSessionFrames : public SessionFrameReader {
  public:
    // options: the plugin's own settings (Cuvis: settings-dir). The registry outlives the reader.
    PluginSessionFrames(const PluginRegistry& registry, SourceOptions options);
    ~PluginSessionFrames() override;
    // Throws Error: the plugin is not loaded, the session cannot be opened, the measurement is a gap or past
    // the session's end; the plugin's errors name the session as throwFileError does.
    Cube read(const std::filesystem::path& session, const FlightFrame& frame) override;

  private:
    const PluginRegistry& registry_;
    SourceOptions options_;
    std::filesystem::path open_;  // the session source_ reads
    std::unique_ptr<FrameSource> source_;
};

}  // namespace spectramap
