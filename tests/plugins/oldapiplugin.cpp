// A plugin built against the ClassifierPlugin/1 header (before measure() left the interface): it only needs
// to carry the IID and metadata.
#include <QObject>
#include <QtPlugin>

#include "testpluginsentinel.h"

SPECTRAMAP_TEST_PLUGIN_SENTINEL("oldapi")

class OldApiPlugin : public QObject {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID "org.spectramap.ClassifierPlugin/1" FILE "oldapi.json")
};

#include "oldapiplugin.moc"
