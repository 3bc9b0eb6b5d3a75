#pragma once
// The Accuracy dialog's work, synchronous and thread-safe (the dialog runs it on a BackgroundJob): read the
// truth, build the references, classify once without rejection through the plugin registry, then derive the
// figures at any threshold and the threshold sweep from the best scores.
#include <QString>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "classify/spectralclassifier.h"
#include "cube/cube.h"
#include "cube/labelraster.h"
#include "evaluate/classmatching.h"
#include "evaluate/confusionmatrix.h"
#include "evaluate/thresholdsweep.h"
#include "spectral/spectrallibrary.h"

namespace spectramap {
class Feedback;
class PluginRegistry;
}  // namespace spectramap

namespace spectramap::gui {

enum class AccuracyReferences {
    Library,     // the workstation's current library, matched to the truth classes by name or by hand
    ClassMeans,  // the mean spectrum of each truth class (an upper bound for these references' quality)
};

struct AccuracyRequest {
    std::shared_ptr<const Cube> cube;
    SpectralLibrary library;  // a copy: the GUI may edit its own while this runs
    AccuracyReferences references = AccuracyReferences::Library;
    std::string classifierId;
    QString truthPath;
    std::vector<double> sweepThresholds;  // natural unit
    // The user's class mapping, truth value -> library class id (0: none), for a truth without class names;
    // without it the classes are matched by name.
    std::optional<std::map<int, int>> libraryClassOfTruth;
};

struct AccuracyOutcome {
    QString error;  // non-empty when the run failed ("canceled" when it was canceled)
    // Why it failed, where the dialog can help: the truth has no class names (truthClasses lists what to
    // map), or it is a georeferenced map-level truth (for the map mode, not a frame).
    bool needsClassMapping = false;
    bool mapLevelTruth = false;
    std::vector<EvaluationClass> truthClasses;
    MatchedBy matchedBy = MatchedBy::Name;
    // Without rejection, labels in the truth's numbering.
    ClassificationResult result;
    std::vector<std::uint16_t> truthLabels;
    std::vector<EvaluationClass> classes;     // truth numbering and names
    std::vector<std::string> unmatchedTruth;  // truth classes no reference matched
    std::vector<SweepRow> sweep;

    bool ok() const { return error.isEmpty(); }
    // The confusion matrix with pixels scoring above `threshold` (natural unit) left unknown.
    ConfusionMatrix matrixAt(double threshold) const;
};

AccuracyOutcome runAccuracy(const PluginRegistry& registry, const AccuracyRequest& request,
                            Feedback* feedback);

}  // namespace spectramap::gui
