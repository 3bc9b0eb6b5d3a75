#pragma once
// The interface of a classifier plugin's root object: a stateless factory of core work objects, so the
// kernels themselves stay plain core classes that are unit-tested without loading anything.
#include <QtPlugin>

#include <memory>

#include "classify/spectralclassifier.h"
#include "plugin/pluginkind.h"

// Bump the number when ClassifierPlugin or SpectralClassifier (or a type they use) changes incompatibly;
// plugins built against the old header are then rejected by the registry (before any of their code runs)
// instead of crashing. /2: SpectralClassifier::measure() left the interface (classifiers are known by plugin
// id only), implementation() joined it.
#define SPECTRAMAP_CLASSIFIER_PLUGIN_IID "org.spectramap.ClassifierPlugin/2"

namespace spectramap {

class ClassifierPlugin {
  public:
    virtual ~ClassifierPlugin() = default;
    // A new, independent work object on every call; never null for a well-behaved plugin.
    virtual std::unique_ptr<SpectralClassifier> createClassifier() const = 0;
};

template <>
struct PluginInterfaceTraits<ClassifierPlugin> {
    static constexpr const char* kind = "classifier";
};

}  // namespace spectramap

Q_DECLARE_INTERFACE(spectramap::ClassifierPlugin, SPECTRAMAP_CLASSIFIER_PLUGIN_IID)
