#pragma once
// One generated demo flight shared by the tests of a suite that only read it (generation is the slow part):
// class MyFiles : public test::GeneratedDemoFlight<myOptions> {}; then TEST_F(MyFiles, ...) reads dir() and
// result().
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

#include "demo/demoflight.h"
#include "testdata.h"

namespace spectramap::test {

template <DemoFlightOptions (*Options)()>
class GeneratedDemoFlight : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = std::make_unique<TempDir>();
        result_ = std::make_unique<DemoFlightResult>(generateDemoFlight(Options(), dir_->path()));
    }
    static void TearDownTestSuite() {
        result_.reset();
        dir_.reset();
    }
    static const std::filesystem::path& dir() { return dir_->path(); }
    static const DemoFlightResult& result() { return *result_; }

  private:
    static inline std::unique_ptr<TempDir> dir_;
    static inline std::unique_ptr<DemoFlightResult> result_;
};

}  // namespace spectramap::test
