#pragma once
// Frame sources over the Cubert Cuvis C SDK: a recorded session file (.cu3s), a live camera and the SDK's
// camera simulation fed from a session. Built against the real SDK where it is found, and in the tests
// against a fake of the same C API subset (tests/fakes/cuvis), so this logic is covered without hardware.
#include <memory>

#include "source/camerarecord.h"
#include "source/framesource.h"
#include "source/sourcerequest.h"

namespace spectramap::cuvis {

// Opens what the request names (Recording: session file; Camera; SimulatedCamera: session file). Throws
// Error with the SDK's own message.
std::unique_ptr<FrameSource> openCuvisSource(const SourceRequest& request);
// A session file's camera record (CameraSourcePlugin::cameraRecord): each measurement's index (its frame
// id and sessionFrame), capture time and GPS fix where it has one, without converting a cube. Gaps are no
// frames. Throws Error naming the file: not a session, no measurements, a measurement without a time.
CameraRecord readSessionRecord(const SourceRequest& request);

// 12-bit raw samples (0..4095) to the pipeline's 8-bit (value >> 4, saturated) or 16-bit (as they are)
// samples. Exposed for tests.
void convertRaw12(const std::uint16_t* raw, std::size_t count, CubeDepth depth, Cube& out);

inline constexpr double kDefaultFovDeg = 35.0;  // Ultris X20 Plus lens, across the image width

}  // namespace spectramap::cuvis
