// The Cuvis source plugin: a stateless factory around the Cuvis frame sources (cuvissource.h).
#include <QObject>

#include "cuvissource.h"
#include "plugin/camerasourceplugin.h"

namespace spectramap {

class CuvisPlugin : public QObject, public CameraSourcePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID SPECTRAMAP_CAMERA_SOURCE_PLUGIN_IID FILE "cuvis.json")
    Q_INTERFACES(spectramap::CameraSourcePlugin)

  public:
    std::vector<SourceTargetInfo> targets() const override {
        using T = SourceRequest::Target;
        return {
            {T::Recording,
             "session",
             "a Cuvis session file: each measurement's cube, GPS, capture time and distance (height above "
             "ground); field of view from --fov-deg (default 35)",
             {".cu3s"}},
            {T::Camera,
             "camera",
             "a live Cubert camera, set up with the options below (--source-option KEY=VALUE)",
             {}},
            {T::SimulatedCamera,
             "simulated-camera",
             "the SDK's camera simulation fed from a session file (--simulate)",
             {".cu3s"}},
        };
    }

    SourceProbe probe(const SourceRequest& request) const override {
        SourceProbe probe;
        if (request.target == SourceRequest::Target::Camera) {
            probe.canOpen = true;
            probe.targetName = "camera";
            return probe;
        }
        const std::string ext = request.path.extension().string();
        if (ext != ".cu3s") {
            probe.reason = request.path.string() + ": not a Cuvis session file (.cu3s)";
            return probe;
        }
        probe.canOpen = true;
        probe.targetName =
            request.target == SourceRequest::Target::SimulatedCamera ? "simulated-camera" : "session";
        return probe;
    }

    std::unique_ptr<FrameSource> open(const SourceRequest& request) const override {
        return cuvis::openCuvisSource(request);
    }

    CameraRecord cameraRecord(const SourceRequest& request) const override {
        return cuvis::readSessionRecord(request);
    }
};

}  // namespace spectramap

#include "cuvisplugin.moc"
