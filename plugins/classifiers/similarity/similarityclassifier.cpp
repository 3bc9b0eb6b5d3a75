#include "similarity/similarityclassifier.h"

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
struct AlignedFloats {
    explicit AlignedFloats(std::size_t n)
        : data(static_cast<float*>(::operator new[](n * sizeof(float), std::align_val_t{64}))), size(n) {
        std::fill(data, data + n, 0.0f);
    }
    ~AlignedFloats() { ::operator delete[](data, std::align_val_t{64}); }
    AlignedFloats(const AlignedFloats&) = delete;
    AlignedFloats& operator=(const AlignedFloats&) = delete;
    float* data;
    std::size_t size;
};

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
};

PreparedReferences prepare(SimilarityMeasure measure, const std::vector<ClassReference>& sorted, int bands,
                           const ClassifierSettings& settings) {
    PreparedReferences p;
    p.classes = static_cast<int>(sorted.size());
    p.bandsPadded = kernels::paddedBandCount(bands);
    const std::size_t rowFloats = static_cast<std::size_t>(p.classes) * p.bandsPadded;
    p.linearRows = std::make_unique<AlignedFloats>(rowFloats);
    if (measure == SimilarityMeasure::Sid) p.logRows = std::make_unique<AlignedFloats>(rowFloats);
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
                p.invNorm.push_back(1.0 / std::sqrt(sumSq));
                break;
            case SimilarityMeasure::Scm: {
                // Centred reference: <x, r - mean(r)> is the covariance numerator without cancellation.
                const double mean = sum / bands;
                double centredSq = 0;
                for (int b = 0; b < bands; ++b) {
                    row[b] = static_cast<float>(r[b] - mean);
                    centredSq += (r[b] - mean) * (r[b] - mean);
                }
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

bool containsValue(const Cube& cube, std::size_t pixel, double value) {
    return dispatchSampleType(cube.sampleType(), [&](auto tag) {
        using T = decltype(tag);
        const T* s = cube.samples<T>() + pixel * cube.bands();
        for (int b = 0; b < cube.bands(); ++b)
            if (static_cast<double>(s[b]) == value) return true;
        return false;
    });
}

}  // namespace

std::string SimilarityClassifier::implementation() const {
    return kernels::isaName(isa_);
}

ClassificationResult SimilarityClassifier::classify(const Cube& cube,
                                                    const std::vector<ClassReference>& references,
                                                    const ClassifierSettings& settings,
                                                    Feedback* feedback) const {
    if (cube.empty()) throw Error("cannot classify an empty cube");
    const std::vector<ClassReference> sorted = sortedValidatedReferences(measure_, cube, references);
    const PreparedReferences prepared = prepare(measure_, sorted, cube.bands(), settings);
    const int classes = prepared.classes;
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
    if (sid && cube.sampleType() == SampleType::UInt8) {
        logTable.resize(256);
        for (int v = 0; v < 256; ++v) logTable[v] = std::log(std::max(static_cast<float>(v), kSidEpsilon));
    }
    const auto kernel = kernels::dotKernel(isa_);
    const auto& ignore = cube.metadata().dataIgnoreValue;
    const double bandCount = bands;
    const int threads = resolveThreadCount(settings.threads);
    const int chunkCount = (cube.height() + kRowsPerChunk - 1) / kRowsPerChunk;
    std::atomic<int> chunksDone{0};

    parallelForChunks(cube.height(), kRowsPerChunk, threads, [&](int rowBegin, int rowEnd, int) {
        if (feedback && feedback->isCanceled()) throw Canceled{};
        const std::size_t first = static_cast<std::size_t>(rowBegin) * width;
        const std::size_t count = static_cast<std::size_t>(rowEnd - rowBegin) * width;
        // Per-chunk buffers: small (a few rows), reused by the chunk's thread only.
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
        // Pearson correlation is shift-invariant; shifting keeps float sums of large, similar values exact.
        args.centreOnFirstBand = measure_ == SimilarityMeasure::Scm;
        args.dots = dots.data();
        args.moments = moments.data();
        kernel(args);

        for (std::size_t j = 0; j < count; ++j) {
            const std::size_t i = first + j;
            const double* m = &moments[4 * j];
            const float* d = &dots[rowsPerPixel * j];
            result.labels[i] = 0;
            result.bestScore[i] = kNaNf;
            float* classScore = settings.keepClassScores ? &result.classScores[i] : nullptr;
            auto storeScore = [&](int k, double score) {
                if (classScore) classScore[static_cast<std::size_t>(k) * pixels] = static_cast<float>(score);
            };
            if (classScore)
                for (int k = 0; k < classes; ++k) storeScore(k, kNaNf);
            const double rawSumSq = m[3];  // 0: all samples zero; NaN or inf: a sample is NaN or infinite
            if (!(rawSumSq > 0) || !std::isfinite(rawSumSq) || (ignore && containsValue(cube, i, *ignore)))
                continue;
            const double sum = m[0], sumSq = m[1];
            int best = -1;
            double bestScore = std::numeric_limits<double>::infinity();
            switch (measure_) {
                case SimilarityMeasure::Sam: {
                    // Best class = largest cosine; only the winner (and requested planes) pay for acos.
                    const double invPixelNorm = 1.0 / std::sqrt(sumSq);
                    double bestCos = -std::numeric_limits<double>::infinity();
                    for (int k = 0; k < classes; ++k) {
                        const double c = d[k] * prepared.invNorm[k];  // cosine x |pixel|: same order
                        if (classScore) storeScore(k, fastAcos(std::clamp(c * invPixelNorm, -1.0, 1.0)));
                        if (c > bestCos) {
                            bestCos = c;
                            best = k;
                        }
                    }
                    bestScore = fastAcos(std::clamp(bestCos * invPixelNorm, -1.0, 1.0));
                    break;
                }
                case SimilarityMeasure::Scm: {
                    const double centredSq = sumSq - sum * sum / bandCount;
                    if (!(centredSq > 0)) break;  // constant spectrum: correlation undefined
                    const double invPixelNorm = 1.0 / std::sqrt(centredSq);
                    double bestRho = -std::numeric_limits<double>::infinity();
                    for (int k = 0; k < classes; ++k) {
                        const double rho = d[k] * prepared.invNorm[k];  // correlation x pixel spread
                        if (classScore) storeScore(k, fastAcos(std::clamp(rho * invPixelNorm, -1.0, 1.0)));
                        if (rho > bestRho) {
                            bestRho = rho;
                            best = k;
                        }
                    }
                    bestScore = fastAcos(std::clamp(bestRho * invPixelNorm, -1.0, 1.0));
                    break;
                }
                case SimilarityMeasure::Euclidean: {
                    double bestSq = std::numeric_limits<double>::infinity();
                    for (int k = 0; k < classes; ++k) {
                        const double distSq = settings.euclideanUnitNorm
                                                  ? std::max(0.0, 2.0 - 2.0 * d[k] / std::sqrt(sumSq))
                                                  : std::max(0.0, sumSq - 2.0 * d[k] + prepared.normSq[k]);
                        if (classScore) storeScore(k, std::sqrt(distSq));
                        if (distSq < bestSq) {
                            bestSq = distSq;
                            best = k;
                        }
                    }
                    bestScore = std::sqrt(bestSq);
                    break;
                }
                case SimilarityMeasure::Sid: {
                    // SID = sum p log p - sum p log q - sum q log p + sum q log q, with p = c(x)/S:
                    //     = SL/S - <c(x), log q>/S - <log c(x), q> + sum q log q   (the log S terms cancel)
                    const double sumXLogX = m[2];
                    for (int k = 0; k < classes; ++k) {
                        const double score =
                            std::max(0.0, sumXLogX / sum - d[k] / sum - d[classes + k] + prepared.entropy[k]);
                        if (classScore) storeScore(k, score);
                        if (score < bestScore) {
                            bestScore = score;
                            best = k;
                        }
                    }
                    break;
                }
            }
            if (best < 0) continue;
            result.bestScore[i] = static_cast<float>(bestScore);
            if (bestScore <= prepared.thresholds[best])
                result.labels[i] = static_cast<std::uint16_t>(prepared.classIds[best]);
        }
        if (feedback) feedback->setProgress(100.0 * (++chunksDone) / chunkCount);
    });
    return result;
}

}  // namespace spectramap
