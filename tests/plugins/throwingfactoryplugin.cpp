// A plugin that loads but whose classifier factory throws a non-spectramap exception: the registry turns it
// into an Error naming the plugin.
#include <QObject>

#include <stdexcept>

#include "plugin/classifierplugin.h"

class ThrowingFactoryPlugin : public QObject, public spectramap::ClassifierPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID SPECTRAMAP_CLASSIFIER_PLUGIN_IID FILE "throwingfactory.json")
    Q_INTERFACES(spectramap::ClassifierPlugin)

  public:
    std::unique_ptr<spectramap::SpectralClassifier> createClassifier() const override {
        throw std::runtime_error("test plugin: kernel initialisation failed");
    }
};

#include "throwingfactoryplugin.moc"
