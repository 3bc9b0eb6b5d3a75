#include "referenceclassifier.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "similarity/similaritymeasure.h"

namespace spectramap {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kSidEpsilon = 1e-12;

double dot(std::span<const double> a, std::span<const double> b) {
    double s = 0;
    for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
    return s;
}

double angleFromCosine(double c) {
    return std::acos(std::clamp(c, -1.0, 1.0));
}

double sam(std::span<const double> x, std::span<const double> r) {
    const double nx = std::sqrt(dot(x, x)), nr = std::sqrt(dot(r, r));
    if (nx == 0 || nr == 0) return kNaN;
    return angleFromCosine(dot(x, r) / (nx * nr));
}

double scm(std::span<const double> x, std::span<const double> r) {
    const double n = static_cast<double>(x.size());
    const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n;
    const double mr = std::accumulate(r.begin(), r.end(), 0.0) / n;
    double sxy = 0, sxx = 0, syy = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        sxy += (x[i] - mx) * (r[i] - mr);
        sxx += (x[i] - mx) * (x[i] - mx);
        syy += (r[i] - mr) * (r[i] - mr);
    }
    if (sxx == 0 || syy == 0) return kNaN;
    return angleFromCosine(sxy / std::sqrt(sxx * syy));
}

double sid(std::span<const double> x, std::span<const double> r) {
    std::vector<double> p(x.size()), q(r.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        p[i] = std::max(x[i], kSidEpsilon);
        q[i] = std::max(r[i], kSidEpsilon);
    }
    const double sp = std::accumulate(p.begin(), p.end(), 0.0), sq = std::accumulate(q.begin(), q.end(), 0.0);
    double d = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double pi = p[i] / sp, qi = q[i] / sq;
        d += (pi - qi) * (std::log(pi) - std::log(qi));
    }
    return d;
}

double euclidean(std::span<const double> x, std::span<const double> r, bool unitNorm) {
    double nx = 1, nr = 1;
    if (unitNorm) {
        nx = std::sqrt(dot(x, x));
        nr = std::sqrt(dot(r, r));
        if (nx == 0 || nr == 0) return kNaN;
    }
    double s = 0;
    for (std::size_t i = 0; i < x.size(); ++i) s += (x[i] / nx - r[i] / nr) * (x[i] / nx - r[i] / nr);
    return std::sqrt(s);
}

}  // namespace

double referenceScore(SimilarityMeasure measure, std::span<const double> pixel,
                      std::span<const double> reference, bool euclideanUnitNorm) {
    for (double v : pixel)
        if (!std::isfinite(v)) return kNaN;
    switch (measure) {
        case SimilarityMeasure::Sam:
            return sam(pixel, reference);
        case SimilarityMeasure::Sid:
            return sid(pixel, reference);
        case SimilarityMeasure::Scm:
            return scm(pixel, reference);
        case SimilarityMeasure::Euclidean:
            return euclidean(pixel, reference, euclideanUnitNorm);
    }
    return kNaN;
}

ClassificationResult classifyReference(SimilarityMeasure measure, const Cube& cube,
                                       const std::vector<ClassReference>& references,
                                       const ClassifierSettings& settings) {
    const std::vector<ClassReference> sorted = sortedValidatedReferences(measure, cube, references);
    const std::size_t n = cube.pixelCount();
    ClassificationResult result;
    result.width = cube.width();
    result.height = cube.height();
    result.labels.assign(n, 0);
    result.bestScore.assign(n, std::numeric_limits<float>::quiet_NaN());
    for (const auto& ref : sorted) result.classIds.push_back(ref.classId);
    if (settings.keepClassScores)
        result.classScores.assign(n * sorted.size(), std::numeric_limits<float>::quiet_NaN());
    const auto& ignore = cube.metadata().dataIgnoreValue;
    for (int y = 0; y < cube.height(); ++y) {
        for (int x = 0; x < cube.width(); ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * cube.width() + x;
            const std::vector<double> spectrum = cube.spectrumAsDouble(x, y);
            const bool allZero =
                std::all_of(spectrum.begin(), spectrum.end(), [](double v) { return v == 0; });
            const bool ignored =
                ignore && std::find(spectrum.begin(), spectrum.end(), *ignore) != spectrum.end();
            if (allZero || ignored) continue;
            double best = std::numeric_limits<double>::infinity();
            int bestIndex = -1;
            for (std::size_t k = 0; k < sorted.size(); ++k) {
                const double score =
                    referenceScore(measure, spectrum, sorted[k].spectrum, settings.euclideanUnitNorm);
                if (settings.keepClassScores) result.classScores[k * n + i] = static_cast<float>(score);
                if (std::isnan(score)) continue;
                if (score < best) {  // strict: ties stay with the lower class id
                    best = score;
                    bestIndex = static_cast<int>(k);
                }
            }
            if (bestIndex < 0) continue;
            result.bestScore[i] = static_cast<float>(best);
            const double threshold = sorted[bestIndex].threshold.value_or(settings.threshold);
            if (best <= threshold) result.labels[i] = static_cast<std::uint16_t>(sorted[bestIndex].classId);
        }
    }
    return result;
}

}  // namespace spectramap
