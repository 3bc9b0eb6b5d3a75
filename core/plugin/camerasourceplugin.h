#pragma once
// The interface of a camera-source plugin's root object: says what it can open and opens it as a core
// FrameSource. Stateless, like every plugin root; the sources it opens own all the state.
#include <QtPlugin>

#include <memory>
#include <string>
#include <vector>

#include "plugin/pluginkind.h"
#include "plugin/sourceoptions.h"  // reading the request's options
#include "source/camerarecord.h"
#include "source/framesource.h"
#include "source/sourcerequest.h"

// Bump when CameraSourcePlugin, FrameSource, Frame or SourceRequest change incompatibly. /2: the camera
// settings left SourceRequest for the options each plugin declares (SourceRequest::options). /3:
// cameraRecord. /4: SourceRequest::sessionFrames and cubesOnly, CameraRecord::radiometry.
#define SPECTRAMAP_CAMERA_SOURCE_PLUGIN_IID "org.spectramap.CameraSourcePlugin/4"

namespace spectramap {

// One kind of thing a source plugin opens, for `spectramap-cli sources` and the GUI's open dialog.
struct SourceTargetInfo {
    SourceRequest::Target target = SourceRequest::Target::Recording;
    std::string name;         // short, stable: "flight", "cube-folder", "cube", "session", "camera"
    std::string description;  // what it is and how to give it
    std::vector<std::string> fileSuffixes;  // ".json", ".cu3s"; empty for folders and cameras
};

// Whether a plugin can open a request, and if not why (so a caller can say which plugin to use).
struct SourceProbe {
    bool canOpen = false;
    std::string targetName;  // which of targets() it would open, when it can
    std::string reason;      // why not, when it cannot
};

class CameraSourcePlugin {
  public:
    virtual ~CameraSourcePlugin() = default;
    virtual std::vector<SourceTargetInfo> targets() const = 0;
    // Cheap: looks at names and headers only, opens nothing for long.
    virtual SourceProbe probe(const SourceRequest& request) const = 0;
    // A new, stopped source. Throws Error naming the file or camera and the problem.
    virtual std::unique_ptr<FrameSource> open(const SourceRequest& request) const = 0;
    // The recording's camera record without reading its cubes (per frame: which measurement, the capture
    // time on the camera's clock, the camera's GPS fix where it has one), for `flight import`: frames name
    // the recording as their cube and their measurement as FlightFrame::sessionFrame. Throws Error naming
    // the file. Default: the plugin keeps no such record.
    virtual CameraRecord cameraRecord(const SourceRequest& request) const {
        throw Error(request.path.string() + ": this source plugin reads no camera record from it");
    }
};

template <>
struct PluginInterfaceTraits<CameraSourcePlugin> {
    static constexpr const char* kind = "source";
};

}  // namespace spectramap

Q_DECLARE_INTERFACE(spectramap::CameraSourcePlugin, SPECTRAMAP_CAMERA_SOURCE_PLUGIN_IID)
