// The Euclidean distance classifier plugin:
// a stateless factory around the similarity kernel library the four built-in classifiers share.
#include <QObject>

#include "plugin/classifierplugin.h"
#include "similarity/classifierfactory.h"

namespace spectramap {

class EuclideanPlugin : public QObject, public ClassifierPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID SPECTRAMAP_CLASSIFIER_PLUGIN_IID FILE "euclidean.json")
    Q_INTERFACES(spectramap::ClassifierPlugin)

  public:
    std::unique_ptr<SpectralClassifier> createClassifier() const override {
        return makeClassifier(SimilarityMeasure::Euclidean);
    }
};

}  // namespace spectramap

#include "euclideanplugin.moc"
