#include "truthoption.h"

#include <algorithm>
#include <cstdio>

#include "cliparser.h"
#include "evaluate/truthnames.h"

namespace spectramap::cli {

void addTruthNamesOption(QCommandLineParser& parser) {
    parser.addOption({"truth-names",
                      "Class names for the truth's ids, as CSV lines id,name (a header line is allowed), so "
                      "that classes are matched by name. Without names, the truth's classes are known by id.",
                      "file.csv"});
}

LabelRaster readTruthOption(const QCommandLineParser& parser) {
    const std::filesystem::path path = pathOption(parser, "truth");
    // The names first: a broken names file is found before a large truth is read.
    std::map<int, std::string> names;
    if (parser.isSet("truth-names")) names = readTruthNames(pathOption(parser, "truth-names"));
    LabelRaster truth = readLabelRaster(path);
    applyTruthNames(truth, names);
    if (truth.noDataPixels > 0)
        std::fprintf(stderr,
                     "note: %zu pixels of %s hold NaN or the no-data value: counted as unlabelled (0)\n",
                     truth.noDataPixels, path.filename().c_str());
    return truth;
}

bool hasClassNames(const LabelRaster& truth) {
    return std::any_of(truth.categories.begin(), truth.categories.end(),
                       [](const LabelCategory& c) { return c.value != 0 && !c.name.empty(); });
}

const char* const kTruthNamesHint = "--truth-names FILE names them (CSV lines id,name)";

}  // namespace spectramap::cli
