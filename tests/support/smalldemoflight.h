#pragma once
// A suite fixture with a small demo flight (6 frames of 48 x 48 px, 24 bands) and a plugin registry,
// generated once per suite: what the pipeline's loop tests run over.
#include <gtest/gtest.h>

#include "demo/demoflight.h"
#include "plugin/pluginregistry.h"
#include "testdata.h"

namespace spectramap::test {

class SmallDemoFlightSuite : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = new TempDir();
        DemoFlightOptions options;
        options.frames = 6;
        options.widthPx = options.heightPx = 48;
        options.bands = 24;
        demo_ = new DemoFlightResult(generateDemoFlight(options, dir_->path() / "demo"));
        registry_ = new PluginRegistry();
    }
    static void TearDownTestSuite() {
        delete registry_;
        delete demo_;
        delete dir_;
        registry_ = nullptr;
        demo_ = nullptr;
        dir_ = nullptr;
    }
    static inline TempDir* dir_ = nullptr;
    static inline DemoFlightResult* demo_ = nullptr;
    static inline PluginRegistry* registry_ = nullptr;
};

}  // namespace spectramap::test
