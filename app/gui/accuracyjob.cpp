#include "accuracyjob.h"

#include <QCoreApplication>

#include <cmath>

#include "classify/libraryreferences.h"
#include "evaluate/referenceevaluation.h"
#include "plugin/pluginregistry.h"
#include "spectral/labelmeans.h"
#include "util/error.h"
#include "util/feedback.h"

namespace spectramap::gui {

namespace {
// lupdate files a free tr() call in this namespace under the context "spectramap::gui" (it cannot see this
// helper), so the strings are looked up there too: otherwise their translations would never be found.
QString tr(const char* text) {
    return QCoreApplication::translate("spectramap::gui", text);
}
}  // namespace

ConfusionMatrix AccuracyOutcome::matrixAt(double threshold) const {
    return ConfusionMatrix(labelsAtThreshold(result, threshold), truthLabels, classes);
}

AccuracyOutcome runAccuracy(const PluginRegistry& registry, const AccuracyRequest& request,
                            Feedback* feedback) {
    AccuracyOutcome outcome;
    try {
        if (!request.cube || request.cube->empty()) throw Error(tr("No cube is shown.").toStdString());
        if (request.truthPath.isEmpty()) throw Error(tr("Choose a truth raster.").toStdString());
        LabelRaster truth;
        try {
            truth = readLabelRaster(request.truthPath.toStdString());
        } catch (const std::exception& e) {
            throw Error(tr("Cannot read the truth raster %1: %2")
                            .arg(request.truthPath, QString::fromUtf8(e.what()))
                            .toStdString());
        }
        const Cube& cube = *request.cube;
        if ((truth.width != cube.width() || truth.height != cube.height()) && truth.geo.hasGeoTransform) {
            outcome.mapLevelTruth = true;
            throw Error(tr("%1 is a map-level truth: a georeferenced raster of %2 x %3 cells of %4 m, not a "
                           "label image of this %5 x %6 pixel frame. Compare it with the stitched map in "
                           "the Map tab.")
                            .arg(request.truthPath)
                            .arg(truth.width)
                            .arg(truth.height)
                            .arg(std::abs(truth.geo.geoTransform[1]), 0, 'g', 4)
                            .arg(cube.width())
                            .arg(cube.height())
                            .toStdString());
        }
        if (truth.width != cube.width() || truth.height != cube.height())
            throw Error(
                tr("The truth raster is %1 x %2 pixels but the cube is %3 x %4: they must be the same "
                   "size.")
                    .arg(truth.width)
                    .arg(truth.height)
                    .arg(cube.width())
                    .arg(cube.height())
                    .toStdString());
        if (feedback && feedback->isCanceled()) throw Canceled{};

        const bool classMeans = request.references == AccuracyReferences::ClassMeans;
        const SpectralLibrary library = classMeans ? libraryFromLabels(cube, truth) : request.library;
        if (library.empty()) throw Error(tr("The library has no classes.").toStdString());
        ClassMatching matching;
        try {
            if (classMeans)
                matching = matchTruthItself(truth);
            else if (request.libraryClassOfTruth)
                matching = matchClassesByHand(library, truth, *request.libraryClassOfTruth);
            else
                matching = matchClasses(library, truth);
        } catch (const TruthNamesMissing&) {
            outcome.needsClassMapping = true;
            outcome.truthClasses = truthClasses(truth);
            throw Error(tr("%1 has no class names, so its values cannot be matched to the library's classes "
                           "by name: choose the library class of each truth value in the class mapping "
                           "table, then evaluate.")
                            .arg(request.truthPath)
                            .toStdString());
        } catch (const std::exception& e) {
            throw Error(tr("The library's classes do not match the truth's: %1")
                            .arg(QString::fromUtf8(e.what()))
                            .toStdString());
        }
        outcome.matchedBy = matching.matchedBy;

        // One run without rejection: every threshold's labels follow from the best scores.
        ClassifierSettings settings;
        outcome.result = registry.createClassifier(request.classifierId)
                             ->classify(cube, referencesForCube(library, cube), settings, feedback);
        outcome.result.labels = toTruthNumbering(outcome.result.labels, matching);
        outcome.truthLabels = std::move(truth.labels);
        outcome.classes = matching.classes;
        outcome.unmatchedTruth = matching.unmatchedTruth;
        outcome.sweep =
            thresholdSweep(outcome.result, outcome.truthLabels, request.sweepThresholds, 0, feedback);
    } catch (const Canceled&) {
        outcome.error = QStringLiteral("canceled");
    } catch (const std::exception& e) {
        outcome.error = QString::fromUtf8(e.what());
    }
    return outcome;
}

}  // namespace spectramap::gui
