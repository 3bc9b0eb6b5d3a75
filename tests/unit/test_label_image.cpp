// The one label-image type: every stage's labels are a LabelImage, so they pass on without conversion.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <cstdint>
#include <string>

#include "classify/spectralclassifier.h"
#include "cube/labelmat.h"
#include "cube/labelraster.h"
#include "errors.h"
#include "segment/areafilter.h"
#include "segment/regionextraction.h"

using namespace spectramap;
using namespace spectramap::test;

TEST(LabelImage, ExtractionTakesMovedLabelsOverWithoutACopy) {
    // A classifier result and a raster read from a file are label images: extraction takes either.
    ClassificationResult result;
    result.image() = LabelImage(6, 4, 3);
    const std::uint16_t* pixels = result.labels.data();
    const RegionMap map = extractRegions(std::move(result.image()));
    EXPECT_EQ(map.labels.data(), pixels);  // the same buffer: taken over, not copied
    EXPECT_EQ(map.regionCount(), 1);

    LabelRaster raster(LabelImage(3, 2, {1, 1, 2, 1, 2, 2}));
    const FilteredRegionMap filtered = extractFilteredRegions(raster.image(), 0);
    EXPECT_EQ(filtered.map.regionCount(), 2);
    EXPECT_EQ(filtered.map.labels, raster.labels);  // an lvalue is copied and left as it was
    EXPECT_EQ(raster.labels.size(), 6u);
}

TEST(LabelImage, ALabelCountThatDoesNotMatchTheSizeIsAnError) {
    LabelImage bad;
    bad.width = 2;
    bad.height = 2;
    bad.labels.assign(5, 0);
    EXPECT_EQ(errorOf([&] { extractRegions(bad); }), "region extraction: 5 labels for a 2 x 2 image");
    EXPECT_EQ(errorOf([&] { extractFilteredRegions(bad, 4); }),
              "region extraction: 5 labels for a 2 x 2 image");
    EXPECT_EQ(errorOf([] { LabelImage(3, 1, {1, 2}); }), "label image: 2 labels for a 3 x 1 image");
    EXPECT_EQ(errorOf([] { LabelImage(-1, 4); }), "label image with a negative size");
}

TEST(LabelImage, TheMatIsAViewAndFromMatCopiesAnyStride) {
    LabelImage image(8, 5);
    cv::rectangle(labelMat(image), cv::Rect(2, 1, 3, 2), cv::Scalar(7), cv::FILLED);
    EXPECT_EQ(image.at(2, 1), 7);
    EXPECT_EQ(image.at(4, 2), 7);
    EXPECT_EQ(image.at(5, 2), 0);
    EXPECT_EQ(image.row(1)[3], 7);

    // A region of interest is not continuous: copied row by row.
    const LabelImage roi = labelImageFromMat(labelMat(image)(cv::Rect(2, 1, 4, 3)));
    EXPECT_EQ(roi.width, 4);
    EXPECT_EQ(roi.height, 3);
    EXPECT_EQ(roi.labels, (std::vector<std::uint16_t>{7, 7, 7, 0, 7, 7, 7, 0, 0, 0, 0, 0}));
    EXPECT_EQ(errorOf([] { labelImageFromMat(cv::Mat(2, 2, CV_8UC1)); }),
              "a label image must be 16-bit single-channel");
}
