#include "spectral/bandruns.h"

#include <cmath>

namespace spectramap {

std::vector<std::pair<std::size_t, std::size_t>> increasingRuns(std::span<const double> wavelengthsNm) {
    std::vector<std::pair<std::size_t, std::size_t>> runs;
    std::size_t first = 0;
    for (std::size_t i = 1; i < wavelengthsNm.size(); ++i)
        if (wavelengthsNm[i] < wavelengthsNm[i - 1]) {
            runs.emplace_back(first, i);
            first = i;
        }
    if (!wavelengthsNm.empty()) runs.emplace_back(first, wavelengthsNm.size());
    return runs;
}

std::vector<std::pair<std::size_t, std::size_t>> drawnRuns(std::span<const double> wavelengthsNm,
                                                           std::span<const double> values) {
    const bool haveWavelengths = wavelengthsNm.size() == values.size();
    const auto runs = haveWavelengths ? increasingRuns(wavelengthsNm)
                                      : std::vector<std::pair<std::size_t, std::size_t>>{{0, values.size()}};
    const auto step = [&](std::size_t i) { return wavelengthsNm[i + 1] - wavelengthsNm[i]; };  // i -> i + 1
    std::vector<std::pair<std::size_t, std::size_t>> pieces;
    for (const auto& [first, end] : runs) {
        std::size_t start = first;
        const auto close = [&](std::size_t stop) {
            if (stop > start) pieces.emplace_back(start, stop);
        };
        for (std::size_t i = first; i < end; ++i) {
            if (!std::isfinite(values[i])) {
                close(i);
                start = i + 1;
                continue;
            }
            if (!haveWavelengths || i + 1 >= end) continue;
            // The steps either side, where the run has them: a gap is far wider than both.
            const bool hasBefore = i > first, hasAfter = i + 2 < end;
            const double here = step(i);
            if ((hasBefore || hasAfter) && (!hasBefore || here > 3 * step(i - 1)) &&
                (!hasAfter || here > 3 * step(i + 1))) {
                close(i + 1);
                start = i + 1;
            }
        }
        close(end);
    }
    return pieces;
}

}  // namespace spectramap
