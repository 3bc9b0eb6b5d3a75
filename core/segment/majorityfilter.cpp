#include "segment/majorityfilter.h"

#include <algorithm>
#include <string>
#include <vector>

#include "util/error.h"

namespace spectramap {

LabelImage majorityFilter(const LabelImage& labels, int kernelPx) {
    if (kernelPx < 1 || kernelPx % 2 == 0)
        throw Error("the majority filter's window must be an odd number of pixels, not " +
                    std::to_string(kernelPx));
    labels.checkSize("majority filter");
    if (kernelPx == 1 || labels.pixelCount() == 0) return labels;
    const int w = labels.width, h = labels.height, r = kernelPx / 2;
    // Dense label numbers so the histogram is small whatever the label values.
    std::vector<int> dense(65536, -1);
    std::vector<std::uint16_t> values;
    for (std::uint16_t v : labels.labels)
        if (dense[v] < 0) dense[v] = static_cast<int>(values.size()), values.push_back(v);
    const int classes = static_cast<int>(values.size());
    if (classes == 1) return labels;
    // Keep the labels in ascending order so ties go to the lowest label.
    std::vector<int> order(classes);
    for (int i = 0; i < classes; ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](int a, int b) { return values[a] < values[b]; });

    LabelImage out(w, h);
    // columnCounts[x * classes + c]: label c's pixels in column x within rows [y - r, y + r].
    std::vector<int> columnCounts(static_cast<std::size_t>(w) * classes, 0);
    auto addRow = [&](int y, int delta) {
        const std::uint16_t* row = labels.row(y);
        for (int x = 0; x < w; ++x)
            columnCounts[static_cast<std::size_t>(x) * classes + dense[row[x]]] += delta;
    };
    for (int y = 0; y <= std::min(r, h - 1); ++y) addRow(y, +1);
    std::vector<int> window(classes);
    for (int y = 0; y < h; ++y) {
        if (y > 0) {
            if (y + r < h) addRow(y + r, +1);
            if (y - r - 1 >= 0) addRow(y - r - 1, -1);
        }
        std::fill(window.begin(), window.end(), 0);
        for (int x = 0; x <= std::min(r, w - 1); ++x)
            for (int c = 0; c < classes; ++c)
                window[c] += columnCounts[static_cast<std::size_t>(x) * classes + c];
        const std::uint16_t* in = labels.row(y);
        std::uint16_t* dst = out.row(y);
        for (int x = 0; x < w; ++x) {
            if (x > 0) {
                if (x + r < w)
                    for (int c = 0; c < classes; ++c)
                        window[c] += columnCounts[static_cast<std::size_t>(x + r) * classes + c];
                if (x - r - 1 >= 0)
                    for (int c = 0; c < classes; ++c)
                        window[c] -= columnCounts[static_cast<std::size_t>(x - r - 1) * classes + c];
            }
            const int own = dense[in[x]];
            int best = own;
            for (int i = 0; i < classes; ++i) {
                const int c = order[i];
                if (window[c] > window[best]) best = c;
            }
            dst[x] = values[best];
        }
    }
    return out;
}

}  // namespace spectramap
