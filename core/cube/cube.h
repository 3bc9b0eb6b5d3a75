#pragma once
// A hyperspectral cube: height x width x bands in one contiguous band-interleaved-by-pixel buffer, so a
// pixel's spectrum is contiguous (what every per-pixel classification kernel wants).
#include <cstddef>
#include <memory>
#include <span>

#include "cube/cubemetadata.h"
#include "cube/sampletype.h"

namespace spectramap {

// A cheap, non-owning view of consecutive rows of a cube (for tiling work across threads).
struct CubeRows {
    const std::byte* data = nullptr;  // first sample of firstRow
    int firstRow = 0;
    int rowCount = 0;
    int width = 0;
    int bands = 0;
    SampleType sampleType = SampleType::UInt8;

    template <typename T>
    const T* samples() const {
        return reinterpret_cast<const T*>(data);
    }
    std::size_t pixelCount() const { return static_cast<std::size_t>(rowCount) * width; }
};

class Cube {
  public:
    Cube() = default;
    // Allocates height x width x bands samples, zero-filled unless zeroFill is false (readers overwrite
    // anyway).
    Cube(int height, int width, int bands, SampleType type, bool zeroFill = true);
    // A moved-from cube is empty (0 x 0 x 0), never a size without a buffer.
    Cube(Cube&& other) noexcept;
    Cube& operator=(Cube&& other) noexcept;
    // Cubes are large: copies are explicit.
    Cube(const Cube&) = delete;
    Cube& operator=(const Cube&) = delete;
    Cube clone() const;

    int height() const { return height_; }
    int width() const { return width_; }
    int bands() const { return bands_; }
    SampleType sampleType() const { return type_; }
    bool empty() const { return sampleCount() == 0; }
    std::size_t pixelCount() const { return static_cast<std::size_t>(height_) * width_; }
    std::size_t sampleCount() const { return pixelCount() * bands_; }
    std::size_t byteSize() const { return sampleCount() * bytesPerSample(type_); }

    std::byte* bytes() { return data_.get(); }
    const std::byte* bytes() const { return data_.get(); }

    // Typed access; throws Error when T does not match the cube's sample type.
    template <typename T>
    T* samples() {
        checkType(SampleTypeOf<T>::value);
        return reinterpret_cast<T*>(data_.get());
    }
    template <typename T>
    const T* samples() const {
        checkType(SampleTypeOf<T>::value);
        return reinterpret_cast<const T*>(data_.get());
    }
    template <typename T>
    std::span<const T> spectrum(int x, int y) const {
        return {samples<T>() + pixelOffset(x, y), static_cast<std::size_t>(bands_)};
    }
    template <typename T>
    std::span<T> spectrum(int x, int y) {
        return {samples<T>() + pixelOffset(x, y), static_cast<std::size_t>(bands_)};
    }

    // Convenience for code that is not speed critical (tests, picking, display).
    double sample(int x, int y, int band) const;
    void setSample(int x, int y, int band, double value);  // rounds and saturates to the sample type
    std::vector<double> spectrumAsDouble(int x, int y) const;

    CubeRows rows(int firstRow, int rowCount) const;

    CubeMetadata& metadata() { return metadata_; }
    const CubeMetadata& metadata() const { return metadata_; }
    bool hasWavelengths() const { return static_cast<int>(metadata_.wavelengthsNm.size()) == bands_; }

  private:
    struct AlignedFree {
        // Constructors rather than a member initializer: unique_ptr needs the deleter default-constructible
        // while Cube is still incomplete.
        AlignedFree() noexcept : bytes(0) {}
        explicit AlignedFree(std::size_t size) noexcept : bytes(size) {}
        std::size_t bytes;  // the buffer's size, for the buffer pool
        void operator()(std::byte* p) const;
    };
    std::size_t pixelOffset(int x, int y) const;
    void checkType(SampleType requested) const;

    int height_ = 0;
    int width_ = 0;
    int bands_ = 0;
    SampleType type_ = SampleType::UInt8;
    std::unique_ptr<std::byte[], AlignedFree> data_;
    CubeMetadata metadata_;
};

}  // namespace spectramap
