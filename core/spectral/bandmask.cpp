#include "spectral/bandmask.h"

#include <cmath>
#include <cstdio>
#include <cstring>

#include "cube/enviheaderfields.h"
#include "util/error.h"
#include "util/parallel.h"
#include "util/text.h"

namespace spectramap {

namespace {

// "1340" or "1339.5": no trailing zeros, ten significant digits (what a session file keeps).
std::string nmText(double nm) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.10g", nm);
    return buffer;
}

[[noreturn]] void throwCubeError(const Cube& cube, const std::string& problem) {
    if (cube.metadata().sourcePath.empty()) throw Error("the cube: " + problem);
    throwFileError(cube.metadata().sourcePath, problem);
}

// Which bands hold a finite sample other than the ignore value somewhere; stops as soon as every
// band has one, so a cube without empty bands costs about one pixel.
template <typename T>
std::vector<bool> bandsWithData(const Cube& cube) {
    const int bands = cube.bands();
    std::vector<bool> found(bands, false);
    std::vector<int> pending(bands);  // only these are looked at in the next pixels
    for (int b = 0; b < bands; ++b) pending[b] = b;
    const std::optional<double> ignore = cube.metadata().dataIgnoreValue;
    const T* s = cube.samples<T>();
    for (std::size_t p = 0; p < cube.pixelCount() && !pending.empty(); ++p, s += bands)
        for (std::size_t i = 0; i < pending.size();) {
            const double v = static_cast<double>(s[pending[i]]);
            if (!std::isfinite(v) || (ignore && v == *ignore)) {
                ++i;
                continue;
            }
            found[pending[i]] = true;
            pending[i] = pending.back();
            pending.pop_back();
        }
    return found;
}

// The comma-separated items of a list, trimmed; an empty text or a trailing comma gives an empty item
// (which no parser below takes).
std::vector<std::string> listItems(const std::string& text) {
    std::vector<std::string> items;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t comma = std::min(text.find(',', start), text.size());
        items.push_back(trimmed(text.substr(start, comma - start)));
        start = comma + 1;
    }
    return items;
}

}  // namespace

std::vector<NmRange> parseNmRanges(const std::string& text) {
    std::vector<NmRange> ranges;
    for (const std::string& item : listItems(text)) {
        // The dash after the first character: the first one may be a sign.
        const std::size_t dash = item.empty() ? std::string::npos : item.find('-', 1);
        const std::optional<double> from =
            dash == std::string::npos ? std::nullopt : parseNumber(item.substr(0, dash));
        const std::optional<double> to =
            dash == std::string::npos ? std::nullopt : parseNumber(item.substr(dash + 1));
        if (!from || !to || !std::isfinite(*from) || !std::isfinite(*to) || *to < *from)
            throw Error("\"" + item + "\" is no wavelength range FROM-TO in nm (such as 1340-1460)");
        ranges.push_back({*from, *to});
    }
    return ranges;
}

std::string nmRangesText(const std::vector<NmRange>& ranges) {
    std::string text;
    for (const NmRange& r : ranges) {
        if (!text.empty()) text += ',';
        text += nmText(r.fromNm) + "-" + nmText(r.toNm);
    }
    return text;
}

std::vector<BandRange> parseBandRanges(const std::string& text) {
    std::vector<BandRange> ranges;
    for (const std::string& item : listItems(text)) {
        const std::size_t dash = item.find('-');
        const std::optional<double> first = parseNumber(item.substr(0, dash));
        const std::optional<double> last =
            dash == std::string::npos ? first : parseNumber(item.substr(dash + 1));
        const auto isBandNumber = [](const std::optional<double>& v) {
            return v && *v >= 1 && *v <= 1e9 && *v == std::floor(*v);
        };
        if (!isBandNumber(first) || !isBandNumber(last) || *last < *first)
            throw Error("\"" + item +
                        "\" is no band number or range FIRST-LAST (bands count from 1, such as 1-120)");
        ranges.push_back({static_cast<int>(*first), static_cast<int>(*last)});
    }
    return ranges;
}

std::string bandRangesText(const std::vector<BandRange>& ranges) {
    std::string text;
    for (const BandRange& r : ranges) {
        if (!text.empty()) text += ',';
        text += std::to_string(r.first);
        if (r.last != r.first) text += "-" + std::to_string(r.last);
    }
    return text;
}

const char* bandUseName(BandUse use) {
    switch (use) {
        case BandUse::Kept:
            return "kept";
        case BandUse::BadBandList:
            return "bbl";
        case BandUse::NoData:
            return "no data";
        case BandUse::Excluded:
            return "excluded";
    }
    return "?";
}

int BandMask::keptCount() const {
    int n = 0;
    for (BandUse u : uses_) n += u == BandUse::Kept;
    return n;
}

std::vector<int> BandMask::keptBands() const {
    std::vector<int> kept;
    for (int b = 0; b < bands(); ++b)
        if (this->kept(b)) kept.push_back(b);
    return kept;
}

namespace {

// The error for a mask without a kept band: the selection's doing, or the cube's own bands.
void refuseEmptyMask(const Cube& cube, const BandMask& mask, const BandSelection& selection) {
    const int bands = mask.bands();
    if (bands == 0 || mask.keptCount() > 0) return;
    int excluded = 0;
    for (int b = 0; b < bands; ++b) excluded += mask.use(b) == BandUse::Excluded;
    std::string chosen;
    if (!selection.excludeNm.empty()) chosen = "--exclude-nm " + nmRangesText(selection.excludeNm);
    if (!selection.useBands.empty())
        chosen +=
            (chosen.empty() ? "" : " with ") + std::string("--bands ") + bandRangesText(selection.useBands);
    throwCubeError(cube, excluded > 0 ? chosen + " leaves no band of " + std::to_string(bands) +
                                            " to classify with (the others are bad or hold no data)"
                                      : "every band is bad (bbl) or holds no data in every pixel: no band "
                                        "left to classify with");
}

}  // namespace

BandMask cubeDataBands(const Cube& cube) {
    const int bands = cube.bands();
    std::vector<BandUse> uses(bands, BandUse::Kept);
    const auto& fields = cube.metadata().sourceFields;
    if (const auto it = fields.find("bbl"); it != fields.end() && !trimmed(it->second).empty()) {
        const std::vector<double> bbl =
            parseEnviNumberList(it->second, cube.metadata().sourcePath, "bbl (bad band list)");
        if (static_cast<int>(bbl.size()) != bands)
            throwCubeError(cube, "the bad band list (bbl) has " + std::to_string(bbl.size()) +
                                     " entries for " + std::to_string(bands) + " bands");
        for (int b = 0; b < bands; ++b)
            if (bbl[b] == 0) uses[b] = BandUse::BadBandList;
    }
    if (!cube.empty()) {
        const std::vector<bool> withData =
            dispatchSampleType(cube.sampleType(), [&](auto t) { return bandsWithData<decltype(t)>(cube); });
        for (int b = 0; b < bands; ++b)
            if (uses[b] == BandUse::Kept && !withData[b]) uses[b] = BandUse::NoData;
    }
    BandMask mask(std::move(uses));
    refuseEmptyMask(cube, mask, {});
    return mask;
}

BandMask withSelection(const BandMask& dataBands, const Cube& cube, const BandSelection& selection) {
    const std::vector<NmRange>& excludeNm = selection.excludeNm;
    const int bands = cube.bands();
    if (dataBands.bands() != bands)
        throw Error("a band mask of " + std::to_string(dataBands.bands()) + " bands for a cube of " +
                    std::to_string(bands));
    std::vector<BandUse> uses(bands);
    for (int b = 0; b < bands; ++b) uses[b] = dataBands.use(b);
    if (!excludeNm.empty()) {
        if (!cube.hasWavelengths())
            throwCubeError(cube, "--exclude-nm needs wavelengths, and the cube has none");
        for (int b = 0; b < bands; ++b)
            for (const NmRange& r : excludeNm)
                if (uses[b] == BandUse::Kept && r.contains(cube.metadata().wavelengthsNm[b]))
                    uses[b] = BandUse::Excluded;
    }
    if (!selection.useBands.empty()) {
        for (const BandRange& r : selection.useBands)
            if (r.last > bands)
                throwCubeError(cube, "--bands " + bandRangesText(selection.useBands) + " names band " +
                                         std::to_string(r.last) + ", and the cube has " +
                                         std::to_string(bands) + " bands");
        for (int b = 0; b < bands; ++b) {
            bool listed = false;
            for (const BandRange& r : selection.useBands) listed = listed || r.contains(b + 1);
            if (uses[b] == BandUse::Kept && !listed) uses[b] = BandUse::Excluded;
        }
    }
    BandMask mask(std::move(uses));
    refuseEmptyMask(cube, mask, selection);
    return mask;
}

BandMask bandMaskFor(const Cube& cube, const BandSelection& selection) {
    const BandMask dataBands = cubeDataBands(cube);
    return selection.empty() ? dataBands : withSelection(dataBands, cube, selection);
}

Cube keepBands(const Cube& cube, const BandMask& mask, int threads) {
    if (mask.bands() != cube.bands())
        throw Error("the band mask has " + std::to_string(mask.bands()) + " bands, the cube " +
                    std::to_string(cube.bands()));
    const std::vector<int> kept = mask.keptBands();
    const int keptCount = static_cast<int>(kept.size());
    Cube out(cube.height(), cube.width(), keptCount, cube.sampleType(), false);
    // The kept bands as runs of consecutive bands: one copy per run and pixel (a few runs, not one copy per
    // band: that took ten times the classification on a 1000 x 1000 x 164 frame).
    struct Run {
        std::size_t fromByte, toByte, bytes;
    };
    const std::size_t sampleBytes = bytesPerSample(cube.sampleType());
    std::vector<Run> runs;
    for (int k = 0; k < keptCount; ++k) {
        if (!runs.empty() && k > 0 && kept[k] == kept[k - 1] + 1) {
            runs.back().bytes += sampleBytes;
            continue;
        }
        runs.push_back({kept[k] * sampleBytes, k * sampleBytes, sampleBytes});
    }
    const std::size_t inPixelBytes = sampleBytes * cube.bands();
    const std::size_t outPixelBytes = sampleBytes * keptCount;
    const std::size_t rowPixels = static_cast<std::size_t>(cube.width());
    parallelForChunks(cube.height(), 16, threads, [&](int firstRow, int endRow, int) {
        const std::byte* in = cube.bytes() + firstRow * rowPixels * inPixelBytes;
        std::byte* o = out.bytes() + firstRow * rowPixels * outPixelBytes;
        const std::size_t pixels = (endRow - firstRow) * rowPixels;
        for (std::size_t p = 0; p < pixels; ++p, in += inPixelBytes, o += outPixelBytes)
            for (const Run& r : runs) std::memcpy(o + r.toByte, in + r.fromByte, r.bytes);
    });

    CubeMetadata meta = cube.metadata();
    const auto pick = [&](auto& perBand) {
        if (static_cast<int>(perBand.size()) != cube.bands()) return;
        std::remove_reference_t<decltype(perBand)> picked;
        for (int b : kept) picked.push_back(perBand[b]);
        perBand = std::move(picked);
    };
    pick(meta.wavelengthsNm);
    pick(meta.fwhmNm);
    pick(meta.bandNames);
    meta.sourceFields.erase("bbl");  // it described the bands before compaction
    out.metadata() = std::move(meta);
    return out;
}

const Cube& cubeOfKeptBands(const Cube& cube, const BandMask& mask, Cube& storage, int threads) {
    if (mask.allKept()) return cube;
    storage = keepBands(cube, mask, threads);
    return storage;
}

BandAffine keepBands(const BandAffine& affine, const BandMask& mask) {
    if (affine.bands() != mask.bands())
        throw Error("the calibration has " + std::to_string(affine.bands()) + " bands, the cube " +
                    std::to_string(mask.bands()));
    BandAffine out;
    for (int b : mask.keptBands()) {
        out.scale.push_back(affine.scale[b]);
        out.shift.push_back(affine.shift[b]);
    }
    return out;
}

}  // namespace spectramap
