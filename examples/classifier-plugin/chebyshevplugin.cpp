// The plugin's root object: a stateless factory. Q_PLUGIN_METADATA embeds chebyshev.json, which the registry
// reads and checks (id, kind, apiVersion against the IID's version, threshold unit/range/default) before any
// of this code runs.
#include <QObject>

#include "chebyshevclassifier.h"
#include "plugin/classifierplugin.h"

class ChebyshevPlugin : public QObject, public spectramap::ClassifierPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID SPECTRAMAP_CLASSIFIER_PLUGIN_IID FILE "chebyshev.json")
    Q_INTERFACES(spectramap::ClassifierPlugin)

  public:
    std::unique_ptr<spectramap::SpectralClassifier> createClassifier() const override {
        return std::make_unique<chebyshev::ChebyshevClassifier>();
    }
};

#include "chebyshevplugin.moc"
