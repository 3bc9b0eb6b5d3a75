#include "cube/cube.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <new>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "cube/cubebufferpool.h"
#include "util/error.h"

namespace spectramap {

namespace {

template <typename T>
T saturateTo(double value) {
    if constexpr (std::is_floating_point_v<T>) {
        return static_cast<T>(value);
    } else {
        if (std::isnan(value)) return T{0};
        const double rounded = std::nearbyint(value);
        return static_cast<T>(std::clamp(rounded, static_cast<double>(std::numeric_limits<T>::min()),
                                         static_cast<double>(std::numeric_limits<T>::max())));
    }
}
}  // namespace

void Cube::AlignedFree::operator()(std::byte* p) const {
    releaseCubeBuffer(p, bytes);
}

Cube::Cube(int height, int width, int bands, SampleType type, bool zeroFill)
    : height_(height), width_(width), bands_(bands), type_(type) {
    if (height < 0 || width < 0 || bands < 0)
        throw Error("cube dimensions must not be negative: " + std::to_string(height) + " x " +
                    std::to_string(width) + " x " + std::to_string(bands));
    const std::size_t size = byteSize();
    if (size == 0) return;
    data_ = std::unique_ptr<std::byte[], AlignedFree>(acquireCubeBuffer(size), AlignedFree{size});
    if (zeroFill) std::memset(data_.get(), 0, size);
}

Cube::Cube(Cube&& other) noexcept
    : height_(std::exchange(other.height_, 0)),
      width_(std::exchange(other.width_, 0)),
      bands_(std::exchange(other.bands_, 0)),
      type_(other.type_),
      data_(std::move(other.data_)),
      metadata_(std::move(other.metadata_)) {}

Cube& Cube::operator=(Cube&& other) noexcept {
    if (this == &other) return *this;
    height_ = std::exchange(other.height_, 0);
    width_ = std::exchange(other.width_, 0);
    bands_ = std::exchange(other.bands_, 0);
    type_ = other.type_;
    data_ = std::move(other.data_);
    metadata_ = std::move(other.metadata_);
    return *this;
}

Cube Cube::clone() const {
    Cube copy(height_, width_, bands_, type_, false);
    if (byteSize() > 0) std::memcpy(copy.data_.get(), data_.get(), byteSize());
    copy.metadata_ = metadata_;
    return copy;
}

void Cube::checkType(SampleType requested) const {
    if (requested != type_)
        throw Error("cube holds " + std::string(sampleTypeName(type_)) + " samples, not " +
                    std::string(sampleTypeName(requested)));
}

std::size_t Cube::pixelOffset(int x, int y) const {
    if (x < 0 || y < 0 || x >= width_ || y >= height_)
        throw Error("pixel " + std::to_string(x) + "," + std::to_string(y) + " is outside the " +
                    std::to_string(width_) + " x " + std::to_string(height_) + " cube");
    return (static_cast<std::size_t>(y) * width_ + x) * bands_;
}

double Cube::sample(int x, int y, int band) const {
    if (band < 0 || band >= bands_) throw Error("band " + std::to_string(band) + " is outside the cube");
    const std::size_t index = pixelOffset(x, y) + band;
    return dispatchSampleType(type_, [&](auto tag) {
        using T = decltype(tag);
        return static_cast<double>(reinterpret_cast<const T*>(data_.get())[index]);
    });
}

void Cube::setSample(int x, int y, int band, double value) {
    if (band < 0 || band >= bands_) throw Error("band " + std::to_string(band) + " is outside the cube");
    const std::size_t index = pixelOffset(x, y) + band;
    dispatchSampleType(type_, [&](auto tag) {
        using T = decltype(tag);
        reinterpret_cast<T*>(data_.get())[index] = saturateTo<T>(value);
    });
}

std::vector<double> Cube::spectrumAsDouble(int x, int y) const {
    const std::size_t offset = pixelOffset(x, y);
    std::vector<double> out(bands_);
    dispatchSampleType(type_, [&](auto tag) {
        using T = decltype(tag);
        const T* p = reinterpret_cast<const T*>(data_.get()) + offset;
        for (int b = 0; b < bands_; ++b) out[b] = static_cast<double>(p[b]);
    });
    return out;
}

CubeRows Cube::rows(int firstRow, int rowCount) const {
    if (firstRow < 0 || rowCount < 0 || firstRow + rowCount > height_)
        throw Error("rows " + std::to_string(firstRow) + "+" + std::to_string(rowCount) +
                    " are outside the cube");
    CubeRows view;
    view.data = data_.get() + static_cast<std::size_t>(firstRow) * width_ * bands_ * bytesPerSample(type_);
    view.firstRow = firstRow;
    view.rowCount = rowCount;
    view.width = width_;
    view.bands = bands_;
    view.sampleType = type_;
    return view;
}

}  // namespace spectramap
