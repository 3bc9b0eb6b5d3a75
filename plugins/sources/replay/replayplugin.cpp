// The file-replay source plugin: a stateless factory around the core ReplaySource.
#include <QObject>

#include "plugin/camerasourceplugin.h"
#include "source/recording.h"
#include "source/replaysource.h"
#include "source/telemetrycsv.h"

namespace spectramap {

class ReplayPlugin : public QObject, public CameraSourcePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID SPECTRAMAP_CAMERA_SOURCE_PLUGIN_IID FILE "replay.json")
    Q_INTERFACES(spectramap::CameraSourcePlugin)

  public:
    std::vector<SourceTargetInfo> targets() const override {
        using T = SourceRequest::Target;
        return {
            {T::Recording,
             "flight",
             std::string("a flight file (") + kFlightFileName + ") or the folder holding it",
             {".json"}},
            {T::Recording,
             "cube-folder",
             std::string("a folder of cubes with ") + kTelemetryFileName +
                 " (cube,time_utc,latitude_deg,longitude_deg,altitude_m,height_agl_m,heading_deg[,fov_deg])",
             {".csv"}},
            {T::Recording,
             "cube",
             "a single cube (ENVI, GeoTIFF, .mat) with its pose given (--pose, --fov-deg)",
             {".img", ".hdr", ".tif", ".mat"}},
        };
    }

    SourceProbe probe(const SourceRequest& request) const override {
        SourceProbe probe;
        if (request.target != SourceRequest::Target::Recording) {
            probe.reason = "it replays recordings and cannot open a " + sourceTargetName(request.target);
            return probe;
        }
        const auto kind = detectRecording(request.path, &probe.reason);
        if (!kind) return probe;
        probe.canOpen = true;
        probe.targetName = recordingKindName(*kind);
        return probe;
    }

    std::unique_ptr<FrameSource> open(const SourceRequest& request) const override {
        ReplayOptions options;
        options.timing = request.timing;
        options.rateHz = request.rateHz;
        options.loop = request.loop;
        options.sessionFrames = request.sessionFrames;
        return std::make_unique<ReplaySource>(loadRecording(request.path, request.pose, request.fovDeg),
                                              options);
    }
};

}  // namespace spectramap

#include "replayplugin.moc"
