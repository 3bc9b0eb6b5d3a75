#pragma once
// Which bands of a cube every measure uses. A band is left out when the ENVI header's bad band list (`bbl`)
// marks it 0, when it holds no data (the data ignore value or NaN) in every pixel, or when the user excludes
// its wavelength (--exclude-nm). The classifiers compare over the kept bands only, the same bands for every
// class: callers compact the cube (and a calibration) to them with keepBands, so the kernels never see a
// left-out band and a pixel is unknown only when a kept band holds no data.
#include <string>
#include <vector>

#include "cube/cube.h"
#include "spectral/bandaffine.h"

namespace spectramap {

// A closed wavelength interval the user leaves out, in nm.
struct NmRange {
    double fromNm = 0;
    double toNm = 0;
    bool contains(double nm) const { return nm >= fromNm && nm <= toNm; }
    bool operator==(const NmRange&) const = default;
};

// "1340-1460,1790-1960" (spaces allowed); throws Error naming the item that is no range.
std::vector<NmRange> parseNmRanges(const std::string& text);
// The inverse: "1340-1460,1790-1960".
std::string nmRangesText(const std::vector<NmRange>& ranges);

// Band numbers FIRST-LAST, 1-based and inclusive, as ENVI and GDAL number bands (gdal_translate -b).
struct BandRange {
    int first = 1;
    int last = 1;
    bool contains(int bandNumber) const { return bandNumber >= first && bandNumber <= last; }
    bool operator==(const BandRange&) const = default;
};

// "1-120,135-224" or "5" (one band); throws Error naming the item that is no band range.
std::vector<BandRange> parseBandRanges(const std::string& text);
std::string bandRangesText(const std::vector<BandRange>& ranges);

// What the user leaves out of every comparison, besides the bands the cube itself marks bad or empty:
// wavelength ranges (--exclude-nm), and the band numbers to use (--bands; empty: every band).
struct BandSelection {
    std::vector<NmRange> excludeNm;
    std::vector<BandRange> useBands;

    bool empty() const { return excludeNm.empty() && useBands.empty(); }
    bool operator==(const BandSelection&) const = default;
};

enum class BandUse { Kept, BadBandList, NoData, Excluded };
const char* bandUseName(BandUse use);  // "kept", "bbl", "no data", "excluded"

class BandMask {
  public:
    BandMask() = default;
    explicit BandMask(std::vector<BandUse> uses) : uses_(std::move(uses)) {}

    int bands() const { return static_cast<int>(uses_.size()); }
    BandUse use(int band) const { return uses_[band]; }
    bool kept(int band) const { return uses_[band] == BandUse::Kept; }
    int keptCount() const;
    bool allKept() const { return keptCount() == bands(); }
    std::vector<int> keptBands() const;  // ascending band indices

  private:
    std::vector<BandUse> uses_;
};

// The cube's mask: its header's `bbl`, its all-no-data bands, and the user's selection (excludeNm needs
// wavelengths). Throws Error naming the cube's file for a `bbl` whose length is not the band count, for
// --exclude-nm on a cube without wavelengths, for a --bands number past the cube's bands, and when no band
// is left.
BandMask bandMaskFor(const Cube& cube, const BandSelection& selection = {});
// The two steps of bandMaskFor, for a caller that keeps the first per cube (the workstation): the cube's own
// mask (its bbl and the bands without data in any pixel: the one pass over the samples), and the user's
// selection applied to it (no pass over the samples).
BandMask cubeDataBands(const Cube& cube);
BandMask withSelection(const BandMask& dataBands, const Cube& cube, const BandSelection& selection);

// A copy of the kept bands only, with the per-band metadata (wavelengths, FWHM, names) to match; rows split
// over `threads` (0: one per core).
Cube keepBands(const Cube& cube, const BandMask& mask, int threads = 0);
BandAffine keepBands(const BandAffine& affine, const BandMask& mask);
// The cube itself where the mask keeps every band (no copy), else `storage` set to keepBands(cube, mask).
const Cube& cubeOfKeptBands(const Cube& cube, const BandMask& mask, Cube& storage, int threads = 0);

}  // namespace spectramap
