#pragma once
// What a recording's cube header says its values are (ENVI "data units", "reflectance scale factor"; GDAL
// "units"), as a flight's radiometry: only what the header says in so many words. Integer samples without a
// unit are not taken for raw counts (a reflectance cube may be stored as integers): they stay Unknown.
#include "calibrate/radiometry.h"
#include "cube/cubemetadata.h"
#include "cube/sampletype.h"

namespace spectramap {

Radiometry headerRadiometry(const CubeMetadata& metadata, SampleType sampleType);

}  // namespace spectramap
