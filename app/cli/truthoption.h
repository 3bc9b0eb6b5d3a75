#pragma once
// How the commands that compare with a ground truth read it: --truth FILE (any label raster, integer or whole
// numbers stored as floats) and --truth-names FILE (CSV id,name for a truth that carries bare ids), with
// notes on stderr about what was read. Declared and read in one place.
#include <QCommandLineParser>

#include "cube/labelraster.h"

namespace spectramap::cli {

// --truth-names (--truth itself is declared by each command: its help differs).
void addTruthNamesOption(QCommandLineParser& parser);
// The --truth raster, named by --truth-names where given. A note on stderr says how many pixels held NaN or
// the no-data value (read as unlabelled).
LabelRaster readTruthOption(const QCommandLineParser& parser);
// Whether any class of the raster has a name; without, classes are matched by id.
bool hasClassNames(const LabelRaster& truth);
// Appended where a truth without names is the problem.
extern const char* const kTruthNamesHint;

}  // namespace spectramap::cli
