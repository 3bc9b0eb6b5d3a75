#pragma once
// A label image: one class label per pixel, 0 = unknown (unclassified, unlabelled), row-major. The one type
// every stage hands labels on in: the classifier's result, a label raster read from or written to a file,
// and the label image a region map keeps consistent with its regions all are one (they derive from it), so
// labels go from stage to stage without conversion. cube/labelmat.h gives a cv::Mat view for OpenCV work.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace spectramap {

struct LabelImage {
    int width = 0;
    int height = 0;
    std::vector<std::uint16_t> labels;  // row-major, width * height; 0 = unknown

    LabelImage() = default;
    // width x height pixels of one label; throws Error for a negative size.
    LabelImage(int width, int height, std::uint16_t fill = 0);
    // Takes the labels over; throws Error unless there are width * height of them.
    LabelImage(int width, int height, std::vector<std::uint16_t> labels);

    std::size_t pixelCount() const {
        return static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    }
    std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width + x; }
    std::uint16_t at(int x, int y) const { return labels[index(x, y)]; }
    std::uint16_t& at(int x, int y) { return labels[index(x, y)]; }
    const std::uint16_t* row(int y) const { return labels.data() + index(0, y); }
    std::uint16_t* row(int y) { return labels.data() + index(0, y); }

    // The label image alone (for a derived result, raster or map: without its scores, categories or regions).
    const LabelImage& image() const { return *this; }
    LabelImage& image() { return *this; }
    // Throws Error("<what>: N labels for a W x H image") when the size and the label count disagree.
    void checkSize(const std::string& what) const;

    bool operator==(const LabelImage&) const = default;
};

}  // namespace spectramap
