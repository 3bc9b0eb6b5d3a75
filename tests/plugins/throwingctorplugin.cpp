// A plugin whose root object throws in its constructor (what a plugin that cannot find its device or licence
// typically does): the registry must record it as failed with the message and go on.
#include <QObject>

#include <stdexcept>

#include "plugin/classifierplugin.h"

class ThrowingCtorPlugin : public QObject, public spectramap::ClassifierPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID SPECTRAMAP_CLASSIFIER_PLUGIN_IID FILE "throwingctor.json")
    Q_INTERFACES(spectramap::ClassifierPlugin)

  public:
    ThrowingCtorPlugin() { throw std::runtime_error("test plugin: no licence found"); }
    std::unique_ptr<spectramap::SpectralClassifier> createClassifier() const override { return nullptr; }
};

#include "throwingctorplugin.moc"
