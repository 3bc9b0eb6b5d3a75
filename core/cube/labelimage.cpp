#include "cube/labelimage.h"

#include "util/error.h"

namespace spectramap {

LabelImage::LabelImage(int width, int height, std::uint16_t fill) : width(width), height(height) {
    if (width < 0 || height < 0) throw Error("label image with a negative size");
    labels.assign(pixelCount(), fill);
}

LabelImage::LabelImage(int width, int height, std::vector<std::uint16_t> labels)
    : width(width), height(height), labels(std::move(labels)) {
    checkSize("label image");
}

void LabelImage::checkSize(const std::string& what) const {
    if (width < 0 || height < 0 || this->labels.size() != pixelCount())
        throw Error(what + ": " + std::to_string(labels.size()) + " labels for a " + std::to_string(width) +
                    " x " + std::to_string(height) + " image");
}

}  // namespace spectramap
