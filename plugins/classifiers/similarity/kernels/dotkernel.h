#pragma once
// The hot loop of every similarity measure: for each pixel of a block, the dot products of its spectrum with
// a few precomputed reference rows, plus the pixel's own sums. SAM, SCM and Euclidean need <x, r_k>; SID
// needs <c(x), log q_k> and <log c(x), q_k> with c(x) = max(x, eps). Everything else is a cheap per-pixel
// epilogue.
//
// The same source (dotkernel_impl.inc, GCC vector extensions) is compiled three times, for AVX-512, AVX2+FMA
// and baseline x86-64, and the best one the CPU supports is chosen at run time.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cube/sampletype.h"

namespace spectramap::kernels {

inline constexpr int kBandBlock = 16;  // bands are padded to a multiple of this (one AVX-512 register)
inline constexpr float kSidEpsilon =
    1e-12f;  // spectra are clipped at this before normalising and taking logs

constexpr int paddedBandCount(int bands) {
    return (bands + kBandBlock - 1) / kBandBlock * kBandBlock;
}

struct DotKernelArgs {
    const void* pixels = nullptr;  // first sample of the block, BIP, `bands` samples per pixel
    SampleType sampleType = SampleType::UInt8;
    std::size_t pixelCount = 0;
    int bands = 0;
    int bandsPadded = 0;  // paddedBandCount(bands)
    // Row matrices of count rows x bandsPadded floats, zero padded past `bands`.
    const float* linearRows = nullptr;  // dotted with x
    int linearRowCount = 0;
    const float* logRows = nullptr;  // dotted with log(max(x, eps)) (SID)
    int logRowCount = 0;
    bool clipForLog = false;          // SID: use c(x) = max(x, eps) instead of x in linear rows and sums
    const float* logTable = nullptr;  // SID on uint8 cubes: log(max(v, eps)) for v = 0..255 (required there)
    float* logScratch = nullptr;      // SID: bandsPadded floats of scratch for a pixel's logs (optional)
    bool centreOnFirstBand = false;   // SCM: use x - x[0] for float cubes (integer sums are exact anyway)
    // A calibration applied in registers (ClassifierSettings::inputAffine): every sample x becomes
    // scale_b x + shift_b as it is loaded, and "x" below means that value (SCM centres on its first band,
    // SID clips and takes logs of it); the raw sum of squares stays that of the stored samples. bandsPadded
    // floats each, zero past `bands`; null: the samples as stored.
    const float* affineScale = nullptr;
    const float* affineShift = nullptr;
    // SID on uint8 cubes with a calibration: log(max(scale_b v + shift_b, eps)) at [256 b + v], v = 0..255,
    // for every band (optional: without it, and in the AVX-512 build, the logarithms are computed).
    const float* bandLogTable = nullptr;
    // Outputs, per pixel: dots[(linearRowCount + logRowCount) * i + row]; moments[4 * i + {0,1,2,3}] =
    // sum x, sum x^2, sum c(x) log c(x) (x is the transformed sample: c(x) for SID, x - x[0] for SCM), and
    // the sum of the raw samples squared: 0 for an all-zero pixel, non-finite when a sample is NaN or
    // infinite.
    float* dots = nullptr;
    double* moments = nullptr;
};

enum class KernelIsa { Generic, Avx2, Avx512 };
std::string isaName(KernelIsa isa);
// The instruction sets this CPU can run, best last. SPECTRAMAP_KERNEL=generic|avx2|avx512 caps it.
std::vector<KernelIsa> availableIsas();
KernelIsa bestIsa();

using DotKernelFn = void (*)(const DotKernelArgs&);
DotKernelFn dotKernel(KernelIsa isa);

// The integer path for uint8 cubes (intdotkernel_impl.inc): each sample zero-extended to 16 bits and
// multiplied with reference rows quantised to int16 (vpmaddwd: 16 multiply-adds per AVX2 instruction, twice
// the float FMA's 8, and no conversion to float), in exact 32-bit sums. The caller scales the sums back.
struct IntDotKernelArgs {
    const unsigned char* pixels = nullptr;  // first sample of the block, BIP, `bands` samples per pixel
    std::size_t pixelCount = 0;
    int bands = 0;
    int bandsPadded = 0;          // paddedBandCount(bands)
    const short* rows = nullptr;  // rowCount x bandsPadded, zero padded past `bands`, 32-byte aligned
    int rowCount = 0;
    bool withSum = false;  // also sum x (SCM)
    // Optional, with a calibration y_b = scale_b x_b + shift_b folded into the rows (the caller's): the
    // calibrated pixel's own sums, which the rows cannot give exactly, in float beside the exact integer
    // dots: calibratedSumSq[i] = sum y^2 and, withSum, calibratedSum[i] = sum y (instead of sum x). A shift
    // less a constant s keeps the float sums of large, similar values exact where only y - s matters (SCM).
    // bandsPadded floats each, zero padded.
    const float* affineScale = nullptr;
    const float* affineShift = nullptr;
    // Outputs, per pixel: dots[rowCount * i + row] = sum_b x_b q_row,b; sumSq[i] = sum x^2; sum[i] = sum x
    // (withSum only, uncalibrated); the calibrated sums (affineScale only).
    std::int32_t* dots = nullptr;
    std::int32_t* sumSq = nullptr;
    std::int32_t* sum = nullptr;
    float* calibratedSumSq = nullptr;
    float* calibratedSum = nullptr;
};

// The largest |quantised reference value| for which no 32-bit sum can overflow with `bands` uint8 samples:
// 32767 up to 257 bands, less beyond.
constexpr int intRowLimit(int bands) {
    const long long bound = 2147483647LL / (255LL * (bands > 0 ? bands : 1));
    return bound < 32767 ? static_cast<int>(bound) : 32767;
}

using IntDotKernelFn = void (*)(const IntDotKernelArgs&);
IntDotKernelFn intDotKernel(KernelIsa isa);

}  // namespace spectramap::kernels
