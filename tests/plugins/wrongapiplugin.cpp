// A plugin built against a future ClassifierPlugin/3 header: it only needs to carry the IID and metadata.
#include <QObject>
#include <QtPlugin>

#include "testpluginsentinel.h"

SPECTRAMAP_TEST_PLUGIN_SENTINEL("wrongapi")

class WrongApiPlugin : public QObject {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID "org.spectramap.ClassifierPlugin/3" FILE "wrongapi.json")
};

#include "wrongapiplugin.moc"
