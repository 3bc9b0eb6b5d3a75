#include "spectral/bandruns.h"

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

}  // namespace spectramap
