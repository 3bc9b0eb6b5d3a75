#include "source/sourcerequest.h"

namespace spectramap {

std::string sourceTargetName(SourceRequest::Target target) {
    switch (target) {
        case SourceRequest::Target::Recording:
            return "recording";
        case SourceRequest::Target::Camera:
            return "camera";
        case SourceRequest::Target::SimulatedCamera:
            return "simulated-camera";
    }
    return "?";
}

}  // namespace spectramap
