#include "similarity/similarityclassifier.h"

#include <emmintrin.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <new>

#include "similarity/similaritymeasure.h"
#include "util/error.h"
#include "util/feedback.h"
#include "util/parallel.h"

namespace spectramap {

namespace {

using kernels::kSidEpsilon;

constexpr float kNaNf = std::numeric_limits<float>::quiet_NaN();
constexpr int kRowsPerChunk = 8;

// Reference rows on 64-byte boundaries: every 16-float block load then stays inside one cache line
// (a std::vector measured 20-40 % slower with 5 classes).
template <typename T>
struct AlignedArray {
    explicit AlignedArray(std::size_t n)
        : data(static_cast<T*>(::operator new[](n * sizeof(T), std::align_val_t{64}))), size(n) {
        std::fill(data, data + n, T{});
    }
    ~AlignedArray() { ::operator delete[](data, std::align_val_t{64}); }
    AlignedArray(const AlignedArray&) = delete;
    AlignedArray& operator=(const AlignedArray&) = delete;
    T* data;
    std::size_t size;
};
using AlignedFloats = AlignedArray<float>;

// Everything about the references that does not depend on the pixel, in the layout the kernel wants.
struct PreparedReferences {
    int classes = 0;
    int bandsPadded = 0;
    std::unique_ptr<AlignedFloats> linearRows;  // classes x bandsPadded
    std::unique_ptr<AlignedFloats> logRows;     // SID only
    std::vector<double> invNorm;                // SAM, SCM: 1 / |r| (of the centred spectrum for SCM)
    std::vector<double> normSq;                 // Euclidean raw: |r|^2
    std::vector<double> entropy;                // SID: sum q log q
    std::vector<double> thresholds;
    std::vector<int> classIds;
    // The integer path (uint8 cubes; SAM, SCM, Euclidean): the linear rows quantised to int16, row k holding
    // round(row * scale_k); the dot with the real row is then sum / scale_k (intInvScale). The norms above
    // are those of the quantised rows, so SAM and SCM are exact for the reference as quantised.
    std::unique_ptr<AlignedArray<short>> intRows;
    std::vector<double> intInvScale;
    std::vector<double> intRowSum;  // SCM: sum of the quantised centred row (rounding leaves it non-zero)
};

// The integer path with a calibration y = a x + c folded in (settings.inputAffine on a uint8 cube). The
// kernel reads the stored bytes x, and <y, rho> = <x, a o rho> + <c, rho> (o: per band), so the int16 rows
// are a o rho_k (rho: the reference, centred for SCM) and <c, rho_k> a constant per class. As on the plain
// path, the norms are those of the reference as quantised, rho'_b = q_b / (s a_b), for which the dots are
// exact. The pixel's own sums, sum y^2 (and sum y for SCM), come from the kernel in float: quantised weights
// a^2 (measured) moved SAM's angles by up to 2e-3 rad, the pixel's norm then no longer matching its dots.
struct FoldedCalibration {
    std::vector<double> shiftDot;    // <c, rho'_k>
    std::vector<double> centring;    // SCM: sum(rho'_k) / bands
    std::vector<double> unitFactor;  // unit-norm Euclidean: 1 / |rho'_k|; else 1
    // SCM: the kernel sums y - s, s the references' mean value (correlation does not see a constant shift,
    // and float sums of y - s keep the digits that sums of large, similar values would lose).
    double centre = 0;
};

// The measures whose only per-pixel work is <x, r_k> and the pixel's sums (SID needs log x, in float).
bool integerPathFits(SimilarityMeasure measure, SampleType type) {
    return type == SampleType::UInt8 && measure != SimilarityMeasure::Sid;
}

// The factor a row is quantised with: its largest |value| to about `limit`, an integer factor where that is
// >= 1, so rows of integers (references picked from a uint8 cube) are quantised without error.
double rowScale(double limit, double largest) {
    if (!(largest > 0)) return 1.0;
    return limit / largest >= 1 ? std::floor(limit / largest) : limit / largest;
}

// q_b = round(row_b s) for the first `bands` values, s scaling the largest |value| to about
// kernels::intRowLimit(bands) (rowScale); returns s.
double quantiseRow(const std::vector<double>& row, int bands, short* q) {
    double largest = 0;
    for (int b = 0; b < bands; ++b) largest = std::max(largest, std::abs(row[b]));
    const double scale = rowScale(kernels::intRowLimit(bands), largest);
    for (int b = 0; b < bands; ++b) q[b] = static_cast<short>(std::lround(row[b] * scale));
    return scale;
}

// Quantises each linear row (quantiseRow); then replaces the norms the epilogue uses by those of the
// quantised rows.
void quantiseRows(SimilarityMeasure measure, const std::vector<std::vector<double>>& rows, int bands,
                  bool euclideanUnitNorm, PreparedReferences& p) {
    p.intRows = std::make_unique<AlignedArray<short>>(static_cast<std::size_t>(p.classes) * p.bandsPadded);
    for (int k = 0; k < p.classes; ++k) {
        short* q = p.intRows->data + static_cast<std::size_t>(k) * p.bandsPadded;
        const double scale = quantiseRow(rows[k], bands, q);
        double sum = 0, sumSq = 0;
        for (int b = 0; b < bands; ++b) {
            sum += q[b];
            sumSq += static_cast<double>(q[b]) * q[b];
        }
        p.intRowSum.push_back(sum);
        double invScale = 1.0 / scale;
        switch (measure) {
            case SimilarityMeasure::Sam:
                p.invNorm[k] = scale / std::sqrt(sumSq);
                break;
            case SimilarityMeasure::Scm:
                p.invNorm[k] = scale / std::sqrt(sumSq - sum * sum / bands);
                break;
            case SimilarityMeasure::Euclidean:
                if (euclideanUnitNorm)
                    invScale = 1.0 / std::sqrt(sumSq);  // the quantised row's direction, unit length
                else
                    p.normSq[k] = sumSq / (scale * scale);
                break;
            case SimilarityMeasure::Sid:
                break;
        }
        p.intInvScale.push_back(invScale);
    }
}

// The rows and constants of FoldedCalibration: replaces p's integer rows (and the norms the epilogue uses) by
// the folded ones. rows: the classes' linear rows in double (the references, centred for SCM).
FoldedCalibration foldCalibration(SimilarityMeasure measure, const std::vector<std::vector<double>>& rows,
                                  const BandAffine& affine, int bands, bool euclideanUnitNorm,
                                  PreparedReferences& p) {
    FoldedCalibration f;
    const std::vector<double>& a = affine.scale;
    const std::vector<double>& c = affine.shift;
    p.intRows = std::make_unique<AlignedArray<short>>(static_cast<std::size_t>(p.classes) * p.bandsPadded);
    auto rowAt = [&](int r) { return p.intRows->data + static_cast<std::size_t>(r) * p.bandsPadded; };
    std::vector<double> scaled(bands);
    for (int k = 0; k < p.classes; ++k) {
        for (int b = 0; b < bands; ++b) scaled[b] = a[b] * rows[k][b];
        const short* q = rowAt(k);
        const double scale = quantiseRow(scaled, bands, rowAt(k));
        double sum = 0, sumSq = 0, shiftDot = 0;
        for (int b = 0; b < bands; ++b) {
            // A band the calibration zeroes (a_b = 0) adds nothing to <x, a o rho>: keep rho there.
            const double rho = a[b] != 0 ? q[b] / (scale * a[b]) : rows[k][b];
            sum += rho;
            sumSq += rho * rho;
            shiftDot += c[b] * rho;
        }
        p.intInvScale.push_back(1.0 / scale);
        f.shiftDot.push_back(shiftDot);
        f.centring.push_back(sum / bands);
        f.unitFactor.push_back(1.0);
        switch (measure) {
            case SimilarityMeasure::Sam:
                p.invNorm[k] = 1.0 / std::sqrt(sumSq);
                break;
            case SimilarityMeasure::Scm:
                p.invNorm[k] = 1.0 / std::sqrt(sumSq - sum * sum / bands);
                break;
            case SimilarityMeasure::Euclidean:
                if (euclideanUnitNorm)
                    f.unitFactor[k] = 1.0 / std::sqrt(sumSq);
                else
                    p.normSq[k] = sumSq;
                break;
            case SimilarityMeasure::Sid:
                break;
        }
    }
    return f;
}

// folded: receives the integer path's folded calibration where settings.inputAffine is set (integerPath
// only).
PreparedReferences prepare(SimilarityMeasure measure, const std::vector<ClassReference>& sorted, int bands,
                           const ClassifierSettings& settings, bool integerPath, FoldedCalibration* folded) {
    PreparedReferences p;
    p.classes = static_cast<int>(sorted.size());
    p.bandsPadded = kernels::paddedBandCount(bands);
    const std::size_t rowFloats = static_cast<std::size_t>(p.classes) * p.bandsPadded;
    p.linearRows = std::make_unique<AlignedFloats>(rowFloats);
    if (measure == SimilarityMeasure::Sid) p.logRows = std::make_unique<AlignedFloats>(rowFloats);
    std::vector<std::vector<double>> linearRows;  // in double, for the integer path
    for (int k = 0; k < p.classes; ++k) {
        const std::vector<double>& r = sorted[k].spectrum;
        float* row = p.linearRows->data + static_cast<std::size_t>(k) * p.bandsPadded;
        p.classIds.push_back(sorted[k].classId);
        p.thresholds.push_back(sorted[k].threshold.value_or(settings.threshold));
        double sumSq = 0, sum = 0;
        for (double v : r) {
            sumSq += v * v;
            sum += v;
        }
        switch (measure) {
            case SimilarityMeasure::Sam:
                for (int b = 0; b < bands; ++b) row[b] = static_cast<float>(r[b]);
                linearRows.push_back(r);
                p.invNorm.push_back(1.0 / std::sqrt(sumSq));
                break;
            case SimilarityMeasure::Scm: {
                // Centred reference: <x, r - mean(r)> is the covariance numerator without cancellation.
                const double mean = sum / bands;
                double centredSq = 0;
                std::vector<double> centred(bands);
                for (int b = 0; b < bands; ++b) {
                    centred[b] = r[b] - mean;
                    row[b] = static_cast<float>(centred[b]);
                    centredSq += centred[b] * centred[b];
                }
                linearRows.push_back(std::move(centred));
                p.invNorm.push_back(1.0 / std::sqrt(centredSq));
                break;
            }
            case SimilarityMeasure::Euclidean:
                if (settings.euclideanUnitNorm) {
                    if (sumSq == 0)
                        throw Error("class \"" + sorted[k].name +
                                    "\" is all zero and has no unit-length form");
                    for (int b = 0; b < bands; ++b) row[b] = static_cast<float>(r[b] / std::sqrt(sumSq));
                } else {
                    for (int b = 0; b < bands; ++b) row[b] = static_cast<float>(r[b]);
                }
                linearRows.push_back(r);  // the unit-length path's scale is the quantised row's norm
                p.normSq.push_back(sumSq);
                break;
            case SimilarityMeasure::Sid: {
                double clippedSum = 0;
                for (double v : r) clippedSum += std::max(v, static_cast<double>(kSidEpsilon));
                float* logRow = p.logRows->data + static_cast<std::size_t>(k) * p.bandsPadded;
                double entropy = 0;
                for (int b = 0; b < bands; ++b) {
                    const double q = std::max(r[b], static_cast<double>(kSidEpsilon)) / clippedSum;
                    row[b] = static_cast<float>(std::log(q));  // dotted with c(x)
                    logRow[b] = static_cast<float>(q);         // dotted with log c(x)
                    entropy += q * std::log(q);
                }
                p.entropy.push_back(entropy);
                break;
            }
        }
    }
    if (integerPath && settings.inputAffine)
        *folded =
            foldCalibration(measure, linearRows, *settings.inputAffine, bands, settings.euclideanUnitNorm, p);
    else if (integerPath)
        quantiseRows(measure, linearRows, bands, settings.euclideanUnitNorm, p);
    return p;
}

// acos to 2e-8 rad (Abramowitz & Stegun 4.4.46): libm's acos per pixel would cost as much as the kernel.
double fastAcos(double x) {
    const double a = std::abs(x);
    const double p =
        1.5707963050 +
        a * (-0.2145988016 +
             a * (0.0889789874 +
                  a * (-0.0501743046 +
                       a * (0.0308918810 + a * (-0.0170881256 + a * (0.0066700901 - a * 0.0012624911))))));
    const double r = std::sqrt(std::max(0.0, 1.0 - a)) * p;
    return x >= 0 ? r : 3.14159265358979323846 - r;
}

// angle[j] = fastAcos(clamp(cosine[j] / sqrt(normSq[j]), -1, 1)), two at a time with SSE2 (baseline x86-64):
// the scalar loop's branches kept GCC from vectorising it, and it was a fifth of SAM's time.
void finishAngles(double* cosineToAngle, const double* normSq, std::size_t count) {
    static constexpr double kA[8] = {1.5707963050, -0.2145988016, 0.0889789874, -0.0501743046,
                                     0.0308918810, -0.0170881256, 0.0066700901, -0.0012624911};
    const __m128d one = _mm_set1_pd(1.0), minusOne = _mm_set1_pd(-1.0), zero = _mm_setzero_pd();
    const __m128d signBit = _mm_set1_pd(-0.0), pi = _mm_set1_pd(3.14159265358979323846);
    std::size_t j = 0;
    for (; j + 2 <= count; j += 2) {
        __m128d x = _mm_div_pd(_mm_loadu_pd(cosineToAngle + j), _mm_sqrt_pd(_mm_loadu_pd(normSq + j)));
        x = _mm_min_pd(_mm_max_pd(x, minusOne), one);
        const __m128d a = _mm_andnot_pd(signBit, x);
        __m128d p = _mm_set1_pd(kA[7]);
        for (int i = 6; i >= 0; --i) p = _mm_add_pd(_mm_mul_pd(p, a), _mm_set1_pd(kA[i]));
        const __m128d r = _mm_mul_pd(_mm_sqrt_pd(_mm_max_pd(_mm_sub_pd(one, a), zero)), p);
        const __m128d negative = _mm_cmplt_pd(x, zero);  // acos(-a) = pi - acos(a)
        const __m128d angle = _mm_or_pd(_mm_andnot_pd(negative, r), _mm_and_pd(negative, _mm_sub_pd(pi, r)));
        _mm_storeu_pd(cosineToAngle + j, angle);
    }
    for (; j < count; ++j)
        cosineToAngle[j] = fastAcos(std::clamp(cosineToAngle[j] / std::sqrt(normSq[j]), -1.0, 1.0));
}

// A calibration the classifier can apply: one finite scale and shift per cube band.
void checkAffine(const BandAffine& affine, int bands) {
    if (affine.bands() != bands || static_cast<int>(affine.shift.size()) != bands)
        throw Error("the calibration has " + std::to_string(affine.bands()) + " scales and " +
                    std::to_string(affine.shift.size()) + " shifts, the cube " + std::to_string(bands) +
                    " bands");
    for (int b = 0; b < bands; ++b)
        if (!std::isfinite(affine.scale[b]) || !std::isfinite(affine.shift[b]))
            throw Error("the calibration of band " + std::to_string(b) + " is not a finite number");
}

bool containsValue(const Cube& cube, std::size_t pixel, double value) {
    return dispatchSampleType(cube.sampleType(), [&](auto tag) {
        using T = decltype(tag);
        const T* s = cube.samples<T>() + pixel * cube.bands();
        for (int b = 0; b < cube.bands(); ++b)
            if (static_cast<double>(s[b]) == value) return true;
        return false;
    });
}

// A chunk's kernel outputs as the epilogue reads them, in double: the float kernel's (DotKernelArgs) ...
struct FloatSums {
    const float* dots;
    const double* moments;
    int classes, rowsPerPixel;
    double dot(std::size_t j, int k) const { return dots[rowsPerPixel * j + k]; }
    double logDot(std::size_t j, int k) const { return dots[rowsPerPixel * j + classes + k]; }
    double sum(std::size_t j) const { return moments[4 * j]; }
    double sumSq(std::size_t j) const { return moments[4 * j + 1]; }
    double sumXLogX(std::size_t j) const { return moments[4 * j + 2]; }
    double rawSumSq(std::size_t j) const { return moments[4 * j + 3]; }
};

// ... or the integer kernel's exact sums, scaled back (IntDotKernelArgs, PreparedReferences::intRows).
// kCentred (SCM): <x, q - mean(q)> = <x, q> - sum(x) sum(q) / n, exactly centred although q is rounded.
template <bool kCentred>
struct IntSums {
    const std::int32_t* dots;
    const std::int32_t* sumSqs;
    const std::int32_t* sums;  // kCentred only
    const double* invScale;    // per class
    const double* centring;    // kCentred: sum(q_k) / bands
    int classes;
    double dot(std::size_t j, int k) const {
        const double d = dots[static_cast<std::size_t>(classes) * j + k];
        if constexpr (kCentred) return (d - sums[j] * centring[k]) * invScale[k];
        return d * invScale[k];
    }
    double logDot(std::size_t, int) const { return 0; }
    double sum(std::size_t j) const { return kCentred ? sums[j] : 0; }
    double sumSq(std::size_t j) const { return sumSqs[j]; }
    double sumXLogX(std::size_t) const { return 0; }
    double rawSumSq(std::size_t j) const { return sumSqs[j]; }
};

// ... or the integer kernel's sums with a calibration folded in (FoldedCalibration): the calibrated pixel's
// dots and its own float sums; the raw sum of squares still tells an all-zero pixel. kCentred (SCM): the
// float sums are of y - s (FoldedCalibration::centre), so sum y = calibratedSum + bands s.
template <bool kCentred>
struct FoldedIntSums {
    const std::int32_t* dots;
    const std::int32_t* rawSumSqs;
    const float* calibratedSumSqs;
    const float* calibratedSums;  // kCentred only
    const double* invScale;       // per class
    const FoldedCalibration& f;
    int classes;
    double bandsTimesCentre;  // bands s
    double calibratedSum(std::size_t j) const { return calibratedSums[j] + bandsTimesCentre; }
    double dot(std::size_t j, int k) const {
        double d = dots[static_cast<std::size_t>(classes) * j + k] * invScale[k] + f.shiftDot[k];
        if constexpr (kCentred) d -= calibratedSum(j) * f.centring[k];  // <y, rho' - mean(rho')>
        return d * f.unitFactor[k];
    }
    double logDot(std::size_t, int) const { return 0; }
    double sum(std::size_t j) const { return kCentred ? calibratedSums[j] : 0; }  // shift-invariant use
    double sumSq(std::size_t j) const { return calibratedSumSqs[j]; }
    double sumXLogX(std::size_t) const { return 0; }
    double rawSumSq(std::size_t j) const { return rawSumSqs[j]; }
};

// The epilogue's first phase: per pixel the best class (-1: none) and its score before the last monotonic
// step (the cosine for SAM and SCM, the squared distance for Euclidean; SID's score itself). The acos and
// sqrt of that step run afterwards in a loop of their own (finishScores), where the CPU overlaps many
// pixels' dependency chains instead of one.
struct EpilogueContext {
    SimilarityMeasure measure;
    const PreparedReferences& prepared;
    const ClassifierSettings& settings;
    const Cube& cube;
    double bands;
    float* classScores;  // first class's plane at pixel 0, or null
    std::size_t pixels;
};

// Keeps the better of (score, k) and (best, bestK): selects, not branches (which class wins is data, and
// mispredicted branches cost more than the arithmetic). Ties keep the lower index, the lower class id.
template <bool kLargerIsBetter>
inline void keepBetter(double score, int k, double& best, int& bestK) {
    const bool better = kLargerIsBetter ? score > best : score < best;
    best = better ? score : best;
    bestK = better ? k : bestK;
}

// kPlanes: the class score planes are wanted (a compile-time flag keeps their tests out of the class loops).
template <SimilarityMeasure kMeasure, bool kPlanes, typename Sums>
void pickBestFor(const EpilogueContext& c, const Sums& s, std::size_t first, std::size_t count, int* best,
                 double* pre, double* normSq) {
    const PreparedReferences& p = c.prepared;
    const int classes = p.classes;
    const auto& ignore = c.cube.metadata().dataIgnoreValue;
    const double* invNorm = p.invNorm.data();
    for (std::size_t j = 0; j < count; ++j) {
        const std::size_t i = first + j;
        best[j] = -1;
        pre[j] = 0;
        normSq[j] = 1;
        float* classScore = kPlanes ? c.classScores + i : nullptr;
        auto storeScore = [&](int k, double score) {
            classScore[static_cast<std::size_t>(k) * c.pixels] = static_cast<float>(score);
        };
        if (classScore)
            for (int k = 0; k < classes; ++k) storeScore(k, kNaNf);
        const double rawSumSq =
            s.rawSumSq(j);  // 0: all samples zero; NaN or inf: a sample is NaN or infinite
        if (!(rawSumSq > 0) || !std::isfinite(rawSumSq) || (ignore && containsValue(c.cube, i, *ignore)))
            continue;
        const double sum = s.sum(j), sumSq = s.sumSq(j);
        int bestK = -1;
        if constexpr (kMeasure == SimilarityMeasure::Sam) {
            // Best class = largest cosine; only the winner (and requested planes) pay for acos, and the
            // pixel's norm is divided out in finishScores.
            const double invPixelNorm = classScore ? 1.0 / std::sqrt(sumSq) : 0.0;
            double bestCos = -std::numeric_limits<double>::infinity();
            for (int k = 0; k < classes; ++k) {
                const double cosine = s.dot(j, k) * invNorm[k];  // cosine x |pixel|: same order
                if (classScore) storeScore(k, fastAcos(std::clamp(cosine * invPixelNorm, -1.0, 1.0)));
                keepBetter<true>(cosine, k, bestCos, bestK);
            }
            pre[j] = bestCos;
            normSq[j] = sumSq;
        } else if constexpr (kMeasure == SimilarityMeasure::Scm) {
            const double centredSq = sumSq - sum * sum / c.bands;
            if (!(centredSq > 0)) continue;  // constant spectrum: correlation undefined
            const double invPixelNorm = classScore ? 1.0 / std::sqrt(centredSq) : 0.0;
            double bestRho = -std::numeric_limits<double>::infinity();
            for (int k = 0; k < classes; ++k) {
                const double rho = s.dot(j, k) * invNorm[k];  // correlation x pixel spread
                if (classScore) storeScore(k, fastAcos(std::clamp(rho * invPixelNorm, -1.0, 1.0)));
                keepBetter<true>(rho, k, bestRho, bestK);
            }
            pre[j] = bestRho;
            normSq[j] = centredSq;
        } else if constexpr (kMeasure == SimilarityMeasure::Euclidean) {
            double bestSq = std::numeric_limits<double>::infinity();
            const bool unitNorm = c.settings.euclideanUnitNorm;
            const double invPixelNorm = 1.0 / std::sqrt(sumSq);
            for (int k = 0; k < classes; ++k) {
                const double distSq = unitNorm ? std::max(0.0, 2.0 - 2.0 * s.dot(j, k) * invPixelNorm)
                                               : std::max(0.0, sumSq - 2.0 * s.dot(j, k) + p.normSq[k]);
                if (classScore) storeScore(k, std::sqrt(distSq));
                keepBetter<false>(distSq, k, bestSq, bestK);
            }
            pre[j] = bestSq;
        } else {
            // SID = sum p log p - sum p log q - sum q log p + sum q log q, with p = c(x)/S:
            //     = SL/S - <c(x), log q>/S - <log c(x), q> + sum q log q   (the log S terms cancel)
            const double sumXLogX = s.sumXLogX(j);
            double bestScore = std::numeric_limits<double>::infinity();
            for (int k = 0; k < classes; ++k) {
                const double score =
                    std::max(0.0, sumXLogX / sum - s.dot(j, k) / sum - s.logDot(j, k) + p.entropy[k]);
                if (classScore) storeScore(k, score);
                keepBetter<false>(score, k, bestScore, bestK);
            }
            pre[j] = bestScore;
        }
        best[j] = bestK;
    }
}

template <typename Sums>
void pickBest(const EpilogueContext& c, const Sums& s, std::size_t first, std::size_t count, int* best,
              double* pre, double* normSq) {
    switch (c.measure) {
        case SimilarityMeasure::Sam:
            return c.classScores
                       ? pickBestFor<SimilarityMeasure::Sam, true>(c, s, first, count, best, pre, normSq)
                       : pickBestFor<SimilarityMeasure::Sam, false>(c, s, first, count, best, pre, normSq);
        case SimilarityMeasure::Scm:
            return c.classScores
                       ? pickBestFor<SimilarityMeasure::Scm, true>(c, s, first, count, best, pre, normSq)
                       : pickBestFor<SimilarityMeasure::Scm, false>(c, s, first, count, best, pre, normSq);
        case SimilarityMeasure::Euclidean:
            return c.classScores ? pickBestFor<SimilarityMeasure::Euclidean, true>(c, s, first, count, best,
                                                                                   pre, normSq)
                                 : pickBestFor<SimilarityMeasure::Euclidean, false>(c, s, first, count, best,
                                                                                    pre, normSq);
        case SimilarityMeasure::Sid:
            return c.classScores
                       ? pickBestFor<SimilarityMeasure::Sid, true>(c, s, first, count, best, pre, normSq)
                       : pickBestFor<SimilarityMeasure::Sid, false>(c, s, first, count, best, pre, normSq);
    }
}

// The second phase: the winners' scores in natural units, then labels where they pass the threshold.
void finishScores(const EpilogueContext& c, std::size_t first, std::size_t count, const int* best,
                  double* pre, const double* normSq, ClassificationResult& result) {
    switch (c.measure) {
        case SimilarityMeasure::Sam:
        case SimilarityMeasure::Scm:
            finishAngles(pre, normSq, count);
            break;
        case SimilarityMeasure::Euclidean:
            for (std::size_t j = 0; j < count; ++j) pre[j] = std::sqrt(pre[j]);
            break;
        case SimilarityMeasure::Sid:
            break;
    }
    for (std::size_t j = 0; j < count; ++j) {
        const std::size_t i = first + j;
        const int k = best[j];
        result.labels[i] = 0;
        result.bestScore[i] = k < 0 ? kNaNf : static_cast<float>(pre[j]);
        if (k >= 0 && pre[j] <= c.prepared.thresholds[k])
            result.labels[i] = static_cast<std::uint16_t>(c.prepared.classIds[k]);
    }
}

}  // namespace

std::string SimilarityClassifier::implementation() const {
    // uint8 cubes take the integer kernel where the measure has one (see integerPathFits).
    return kernels::isaName(isa_) +
           (measure_ == SimilarityMeasure::Sid || !integer_ ? "" : ", int16 on uint8");
}

ClassificationResult SimilarityClassifier::classify(const Cube& cube,
                                                    const std::vector<ClassReference>& references,
                                                    const ClassifierSettings& settings,
                                                    Feedback* feedback) const {
    if (cube.empty()) throw Error("cannot classify an empty cube");
    const std::vector<ClassReference> sorted = sortedValidatedReferences(measure_, cube, references);
    const bool integerPath = integer_ && integerPathFits(measure_, cube.sampleType());
    const BandAffine* affine = settings.inputAffine ? &*settings.inputAffine : nullptr;
    if (affine) checkAffine(*affine, cube.bands());
    FoldedCalibration folded;
    const PreparedReferences prepared =
        prepare(measure_, sorted, cube.bands(), settings, integerPath, &folded);
    const int classes = prepared.classes;
    const bool withSum = measure_ == SimilarityMeasure::Scm;
    if (affine && integerPath && withSum)
        for (const ClassReference& r : sorted)
            for (double v : r.spectrum) folded.centre += v / (static_cast<double>(classes) * cube.bands());
    // The kernels apply a calibration in registers (DotKernelArgs::affineScale, IntDotKernelArgs), zero
    // padded; the integer SCM's shift less the centre.
    AlignedFloats affineScale(affine ? prepared.bandsPadded : 0),
        affineShift(affine ? prepared.bandsPadded : 0);
    for (int b = 0; affine && b < cube.bands(); ++b) {
        affineScale.data[b] = static_cast<float>(affine->scale[b]);
        affineShift.data[b] = static_cast<float>(affine->shift[b] - folded.centre);
    }
    const std::size_t pixels = cube.pixelCount();
    const int width = cube.width();
    const int bands = cube.bands();
    const bool sid = measure_ == SimilarityMeasure::Sid;
    const int rowsPerPixel = sid ? 2 * classes : classes;

    ClassificationResult result;
    result.width = width;
    result.height = cube.height();
    result.labels.resize(pixels);
    result.bestScore.resize(pixels);
    result.classIds = prepared.classIds;
    if (settings.keepClassScores) result.classScores.resize(pixels * classes);

    // uint8 cubes: log(max(v, eps)) from a table (the samples take only 256 values).
    std::vector<float> logTable;
    if (sid && cube.sampleType() == SampleType::UInt8 && !affine) {
        logTable.resize(256);
        for (int v = 0; v < 256; ++v) logTable[v] = std::log(std::max(static_cast<float>(v), kSidEpsilon));
    }
    // Calibrated uint8 SID: the logarithms of every band's 256 calibrated values, as the kernel clips them.
    std::vector<float> bandLogTable;
    if (sid && cube.sampleType() == SampleType::UInt8 && affine) {
        bandLogTable.resize(static_cast<std::size_t>(bands) * 256);
        for (int b = 0; b < bands; ++b)
            for (int v = 0; v < 256; ++v) {
                const float y = affineScale.data[b] * static_cast<float>(v) + affineShift.data[b];
                bandLogTable[static_cast<std::size_t>(b) * 256 + v] = std::log(std::max(y, kSidEpsilon));
            }
    }
    const auto kernel = kernels::dotKernel(isa_);
    const auto intKernel = kernels::intDotKernel(isa_);
    const int threads = resolveThreadCount(settings.threads);
    const int chunkCount = (cube.height() + kRowsPerChunk - 1) / kRowsPerChunk;
    std::atomic<int> chunksDone{0};
    std::vector<double> centring;  // integer SCM: sum(q_k) / bands
    for (double rowSum : prepared.intRowSum) centring.push_back(rowSum / bands);
    const EpilogueContext context{measure_,
                                  prepared,
                                  settings,
                                  cube,
                                  static_cast<double>(bands),
                                  settings.keepClassScores ? result.classScores.data() : nullptr,
                                  pixels};

    parallelForChunks(cube.height(), kRowsPerChunk, threads, [&](int rowBegin, int rowEnd, int) {
        if (feedback && feedback->isCanceled()) throw Canceled{};
        const std::size_t first = static_cast<std::size_t>(rowBegin) * width;
        const std::size_t count = static_cast<std::size_t>(rowEnd - rowBegin) * width;
        // Per-chunk buffers: small (a few rows), reused by the chunk's thread only.
        thread_local std::vector<int> best;
        thread_local std::vector<double> pre, normSq;
        best.resize(count);
        pre.resize(count);
        normSq.resize(count);
        if (integerPath) {
            thread_local std::vector<std::int32_t> intDots, sumSq, sum;
            thread_local std::vector<float> calibratedSumSq, calibratedSum;
            intDots.resize(count * classes);
            sumSq.resize(count);
            sum.resize(withSum && !affine ? count : 0);
            calibratedSumSq.resize(affine ? count : 0);
            calibratedSum.resize(affine && withSum ? count : 0);
            kernels::IntDotKernelArgs args;
            args.pixels = reinterpret_cast<const unsigned char*>(cube.bytes()) + first * bands;
            args.pixelCount = count;
            args.bands = bands;
            args.bandsPadded = prepared.bandsPadded;
            args.rows = prepared.intRows->data;
            args.rowCount = classes;
            args.withSum = withSum;  // calibrated: sum y in float
            args.dots = intDots.data();
            args.sumSq = sumSq.data();
            args.sum = withSum && !affine ? sum.data() : nullptr;
            if (affine) {
                args.affineScale = affineScale.data;
                args.affineShift = affineShift.data;
                args.calibratedSumSq = calibratedSumSq.data();
                args.calibratedSum = withSum ? calibratedSum.data() : nullptr;
            }
            intKernel(args);
            if (affine && withSum)
                pickBest(context,
                         FoldedIntSums<true>{intDots.data(), sumSq.data(), calibratedSumSq.data(),
                                             calibratedSum.data(), prepared.intInvScale.data(), folded,
                                             classes, bands * folded.centre},
                         first, count, best.data(), pre.data(), normSq.data());
            else if (affine)
                pickBest(context,
                         FoldedIntSums<false>{intDots.data(), sumSq.data(), calibratedSumSq.data(), nullptr,
                                              prepared.intInvScale.data(), folded, classes, 0.0},
                         first, count, best.data(), pre.data(), normSq.data());
            else if (withSum)
                pickBest(context,
                         IntSums<true>{intDots.data(), sumSq.data(), sum.data(), prepared.intInvScale.data(),
                                       centring.data(), classes},
                         first, count, best.data(), pre.data(), normSq.data());
            else
                pickBest(context,
                         IntSums<false>{intDots.data(), sumSq.data(), nullptr, prepared.intInvScale.data(),
                                        nullptr, classes},
                         first, count, best.data(), pre.data(), normSq.data());
        } else {
            thread_local std::vector<float> dots;
            thread_local std::vector<double> moments;
            dots.resize(count * rowsPerPixel);
            moments.resize(count * 4);
            kernels::DotKernelArgs args;
            args.pixels = cube.bytes() + first * bands * bytesPerSample(cube.sampleType());
            args.sampleType = cube.sampleType();
            args.pixelCount = count;
            args.bands = bands;
            args.bandsPadded = prepared.bandsPadded;
            args.linearRows = prepared.linearRows->data;
            args.linearRowCount = classes;
            args.logRows = sid ? prepared.logRows->data : nullptr;
            args.logRowCount = sid ? classes : 0;
            args.clipForLog = sid;
            args.logTable = logTable.empty() ? nullptr : logTable.data();
            args.bandLogTable = bandLogTable.empty() ? nullptr : bandLogTable.data();
            thread_local std::vector<float> logScratch;
            logScratch.resize(prepared.bandsPadded);
            args.logScratch = logScratch.data();
            // Pearson correlation is shift-invariant; shifting keeps float sums of large, similar values
            // exact.
            args.centreOnFirstBand = measure_ == SimilarityMeasure::Scm;
            args.affineScale = affine ? affineScale.data : nullptr;
            args.affineShift = affine ? affineShift.data : nullptr;
            args.dots = dots.data();
            args.moments = moments.data();
            kernel(args);
            const FloatSums sums{dots.data(), moments.data(), classes, rowsPerPixel};
            pickBest(context, sums, first, count, best.data(), pre.data(), normSq.data());
        }
        finishScores(context, first, count, best.data(), pre.data(), normSq.data(), result);
        if (feedback) feedback->setProgress(100.0 * (++chunksDone) / chunkCount);
    });
    return result;
}

}  // namespace spectramap
