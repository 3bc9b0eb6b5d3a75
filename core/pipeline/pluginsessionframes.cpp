#include "pipeline/pluginsessionframes.h"

#include "plugin/pluginregistry.h"
#include "util/error.h"

namespace spectramap {

PluginSessionFrames::PluginSessionFrames(const PluginRegistry& registry, SourceOptions options)
    : registry_(registry), options_(std::move(options)) {}

PluginSessionFrames::~PluginSessionFrames() = default;

Cube PluginSessionFrames::read(const std::filesystem::path& session, const FlightFrame& frame) {
    if (!source_ || open_ != session) {
        source_.reset();
        SourceRequest request;
        request.path = session;
        request.timing = ReplayTiming::AsFastAsPossible;
        request.cubesOnly = true;  // the flight has the poses (the drone's log): the replay sets them
        request.fovDeg = frame.pose.fovDeg;
        request.options = options_;
        source_ = registry_.openSource(kSessionSourcePluginId, request);
        source_->start();
        open_ = session;
    }
    const int index = *frame.sessionFrame;
    source_->seek(index);  // says which measurements the session has
    Frame read;
    if (source_->next(0, read) != NextStatus::Frame || read.id != index)
        throw Error("the session has no measurement " + std::to_string(index) + " (a gap in the recording)");
    return std::move(read.cube);
}

}  // namespace spectramap
