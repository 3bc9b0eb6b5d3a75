// Body of the integer dot-product kernel for uint8 cubes (IntDotKernelArgs in dotkernel.h), included by
// dotkernel_{generic,avx2,avx512}.cpp beside dotkernel_impl.inc, in the same private namespace. Intrinsics and
// plain loops only (see dotkernel_impl.inc on why no std:: templates).
//
// Per pixel, per vector of bands: zero-extend the bytes to 16-bit words once, then one vpmaddwd (pmaddwd on
// baseline SSE2) per reference row and a 32-bit add into that row's accumulator. Every product and sum is
// exact: |q| <= intRowLimit(bands) keeps the largest possible sum inside int32. AVX2 and the AVX-512 build
// use 256-bit vectors (16 words: one kBandBlock); baseline x86-64 uses 128-bit SSE2 (8 words). With a
// calibration folded into the rows (affineScale), the first pass also sums the calibrated pixel in float: two
// multiply-adds per 8 bands beside the integer work.

#if defined(__AVX2__)
typedef __m256i WordVector;
constexpr int kWordLanes = 16;
inline WordVector widenBytes(const unsigned char* p) {
    return _mm256_cvtepu8_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)));
}
inline WordVector loadWords(const short* p) {
    return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
}
inline WordVector multiplyAddPairs(WordVector a, WordVector b) {
    return _mm256_madd_epi16(a, b);
}
typedef int Int32Vector __attribute__((vector_size(32)));
// As a vector-extension add, so GCC keeps each accumulator in its register (the intrinsic made it copy all
// of them every iteration).
inline WordVector add32(WordVector a, WordVector b) {
    return (WordVector)((Int32Vector)a + (Int32Vector)b);
}
inline WordVector andBits(WordVector a, WordVector b) {
    return _mm256_and_si256(a, b);
}
inline WordVector zeroWords() {
    return _mm256_setzero_si256();
}
inline WordVector wordsOf(short v) {
    return _mm256_set1_epi16(v);
}
// Half a word vector's lanes as floats (a calibration's sums).
typedef float FloatLanes __attribute__((vector_size(32)));
inline void wordsToFloats(WordVector x, FloatLanes& low, FloatLanes& high) {
    low = (FloatLanes)_mm256_cvtepi32_ps(_mm256_cvtepu16_epi32(_mm256_castsi256_si128(x)));
    high = (FloatLanes)_mm256_cvtepi32_ps(_mm256_cvtepu16_epi32(_mm256_extracti128_si256(x, 1)));
}
// The same straight from the bytes (vpmovzxbd from memory: no extract).
inline void bytesToFloats(const unsigned char* p, FloatLanes& low, FloatLanes& high) {
    low = (FloatLanes)_mm256_cvtepi32_ps(
        _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p))));
    high = (FloatLanes)_mm256_cvtepi32_ps(
        _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p + 8))));
}
// a b + c, fused (the build is ISO C++: GCC does not contract a * b + c itself).
inline FloatLanes mulAdd(FloatLanes a, FloatLanes b, FloatLanes c) {
    return (FloatLanes)_mm256_fmadd_ps((__m256)a, (__m256)b, (__m256)c);
}
inline float sumLanes(FloatLanes v) {
    __m128 s = _mm_add_ps(_mm256_castps256_ps128((__m256)v), _mm256_extractf128_ps((__m256)v, 1));
    s = _mm_add_ps(s, _mm_movehl_ps(s, s));
    return _mm_cvtss_f32(_mm_add_ss(s, _mm_shuffle_ps(s, s, 1)));
}
// The totals of four accumulators, in the four lanes of the result.
inline __m128i reduceFour(const WordVector* a) {
    const __m256i ab = _mm256_hadd_epi32(a[0], a[1]);  // per 128-bit half: a01 a23 b01 b23
    const __m256i cd = _mm256_hadd_epi32(a[2], a[3]);
    const __m256i abcd = _mm256_hadd_epi32(ab, cd);  // per half: a b c d
    return _mm_add_epi32(_mm256_castsi256_si128(abcd), _mm256_extracti128_si256(abcd, 1));
}
#else
typedef __m128i WordVector;
constexpr int kWordLanes = 8;
inline WordVector widenBytes(const unsigned char* p) {
    return _mm_unpacklo_epi8(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p)), _mm_setzero_si128());
}
inline WordVector loadWords(const short* p) {
    return _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
}
inline WordVector multiplyAddPairs(WordVector a, WordVector b) {
    return _mm_madd_epi16(a, b);
}
typedef int Int32Vector __attribute__((vector_size(16)));
inline WordVector add32(WordVector a, WordVector b) {
    return (WordVector)((Int32Vector)a + (Int32Vector)b);
}
inline WordVector andBits(WordVector a, WordVector b) {
    return _mm_and_si128(a, b);
}
inline WordVector zeroWords() {
    return _mm_setzero_si128();
}
inline WordVector wordsOf(short v) {
    return _mm_set1_epi16(v);
}
typedef float FloatLanes __attribute__((vector_size(16)));
inline void wordsToFloats(WordVector x, FloatLanes& low, FloatLanes& high) {
    low = (FloatLanes)_mm_cvtepi32_ps(_mm_unpacklo_epi16(x, _mm_setzero_si128()));
    high = (FloatLanes)_mm_cvtepi32_ps(_mm_unpackhi_epi16(x, _mm_setzero_si128()));
}
inline FloatLanes mulAdd(FloatLanes a, FloatLanes b, FloatLanes c) {
    return a * b + c;
}
inline float sumLanes(FloatLanes v) {
    __m128 s = (__m128)v;
    s = _mm_add_ps(s, _mm_movehl_ps(s, s));
    return _mm_cvtss_f32(_mm_add_ss(s, _mm_shuffle_ps(s, s, 1)));
}
// A 4 x 4 transpose by unpacks (SSE2 has no horizontal add).
inline __m128i reduceFour(const WordVector* a) {
    const __m128i s0 = _mm_add_epi32(_mm_unpacklo_epi32(a[0], a[1]), _mm_unpackhi_epi32(a[0], a[1]));
    const __m128i s1 = _mm_add_epi32(_mm_unpacklo_epi32(a[2], a[3]), _mm_unpackhi_epi32(a[2], a[3]));
    return _mm_add_epi32(_mm_unpacklo_epi64(s0, s1), _mm_unpackhi_epi64(s0, s1));
}
#endif

// One vector of a pixel's bands into the accumulators: kRows reference rows, then (kMoments) sum x^2 and
// (kSum) sum x.
template <int kRows, bool kMoments, bool kSum>
inline void accumulateWords(WordVector x, const short* rows, int stride, WordVector* acc) {
#pragma GCC unroll 8
    for (int r = 0; r < kRows; ++r) acc[r] = add32(acc[r], multiplyAddPairs(x, loadWords(rows + r * stride)));
    if (kMoments) acc[kRows] = add32(acc[kRows], multiplyAddPairs(x, x));
    if (kMoments && kSum) acc[kRows + 1] = add32(acc[kRows + 1], multiplyAddPairs(x, wordsOf(1)));
}

struct IntPixel {
    const unsigned char* samples;
    int fullVectors;  // bands / kWordLanes
    int tail;         // bands % kWordLanes
    bool overRead;    // the tail's full-width load stays inside the block (the next pixel's bytes)
    WordVector tailMask;
};

// A calibration's sums beside the dots (IntDotKernelArgs::affineScale): none, sum y^2, or sum y^2 and sum y.
enum IntCalibration { kUncalibrated, kCalibrated, kCalibratedWithSum };

struct IntAffine {
    const float* scale;
    const float* shift;
};

// One vector of samples (as floats, in two halves) calibrated, y = a x + c, into the sums: sq += y^2 and
// (kCalibratedWithSum) sum += y. Padding lanes have a = c = 0, so y = 0 there.
template <IntCalibration kCalib>
inline void accumulateCalibrated(FloatLanes* y, const IntAffine& affine, int at, FloatLanes& sq,
                                 FloatLanes& sum) {
    constexpr int kHalf = kWordLanes / 2;
    for (int h = 0; h < 2; ++h) {
        FloatLanes a, c;
        __builtin_memcpy(&a, affine.scale + at + h * kHalf, sizeof a);
        __builtin_memcpy(&c, affine.shift + at + h * kHalf, sizeof c);
        y[h] = mulAdd(y[h], a, c);
        if (kCalib == kCalibratedWithSum) sum += y[h];
        sq = mulAdd(y[h], y[h], sq);
    }
}

// A full vector's samples as floats: from the bytes where a load can widen them (AVX2), else the words.
inline void samplesAsFloats(const unsigned char* p, WordVector x, FloatLanes* y) {
#if defined(__AVX2__)
    (void)x;
    bytesToFloats(p, y[0], y[1]);
#else
    (void)p;
    wordsToFloats(x, y[0], y[1]);
#endif
}

// Where a pixel's moments go (IntDotKernelArgs).
struct IntMoments {
    std::int32_t* sumSq;
    std::int32_t* sum;
    float* calibratedSumSq;
    float* calibratedSum;
};

template <int kRows, bool kMoments, bool kSum, IntCalibration kCalib>
inline void intPixelPass(const IntPixel& px, const short* rows, int stride, const IntAffine& affine,
                         std::int32_t* dots, const IntMoments& m) {
    constexpr bool kCalibrate = kMoments && kCalib != kUncalibrated;
    FloatLanes calibratedSq = {}, calibratedSum = {};
    constexpr int kAcc = kRows + (kMoments ? (kSum ? 2 : 1) : 0);
    constexpr int kSlots = (kAcc + 3) / 4 * 4;
    WordVector acc[kSlots];
#pragma GCC unroll 12
    for (int r = 0; r < kSlots; ++r) acc[r] = zeroWords();
    // Two vectors per iteration: GCC then keeps the accumulators in place (one per iteration, it copied each).
#pragma GCC unroll 2
    for (int v = 0; v < px.fullVectors; ++v) {
        const WordVector x = widenBytes(px.samples + v * kWordLanes);
        accumulateWords<kRows, kMoments, kSum>(x, rows + v * kWordLanes, stride, acc);
        if constexpr (kCalibrate) {
            FloatLanes y[2];
            samplesAsFloats(px.samples + v * kWordLanes, x, y);
            accumulateCalibrated<kCalib>(y, affine, v * kWordLanes, calibratedSq, calibratedSum);
        }
    }
    if (px.tail) {
        const int at = px.fullVectors * kWordLanes;
        WordVector x;
        if (px.overRead) {
            x = widenBytes(px.samples + at);
        } else {
            unsigned char copy[kWordLanes] = {};
            for (int i = 0; i < px.tail; ++i) copy[i] = px.samples[at + i];
            x = widenBytes(copy);
        }
        // Padding weights are zero, so only the moments need the next pixel's bytes masked off.
        x = andBits(x, px.tailMask);
        accumulateWords<kRows, kMoments, kSum>(x, rows + at, stride, acc);
        if constexpr (kCalibrate) {
            FloatLanes y[2];
            wordsToFloats(x, y[0], y[1]);
            accumulateCalibrated<kCalib>(y, affine, at, calibratedSq, calibratedSum);
        }
    }
    std::int32_t totals[kSlots];
#pragma GCC unroll 3
    for (int g = 0; g < kSlots; g += 4)
        _mm_storeu_si128(reinterpret_cast<__m128i*>(totals + g), reduceFour(acc + g));
    for (int r = 0; r < kRows; ++r) dots[r] = totals[r];
    if (kMoments) *m.sumSq = totals[kRows];
    if (kMoments && kSum) *m.sum = totals[kRows + 1];
    if constexpr (kCalibrate) *m.calibratedSumSq = sumLanes(calibratedSq);
    if constexpr (kCalibrate && kCalib == kCalibratedWithSum) *m.calibratedSum = sumLanes(calibratedSum);
}

constexpr int kIntRowsPerPass = 8;

template <bool kSum, IntCalibration kCalib>
void intGroupPassFor(int rows, bool first, const IntPixel& px, const short* rowData, int stride,
                     const IntAffine& affine, std::int32_t* dots, const IntMoments& m) {
#define SPECTRAMAP_INT_GROUP(n)                                                                 \
    case n:                                                                                     \
        if (first)                                                                              \
            intPixelPass<n, true, kSum, kCalib>(px, rowData, stride, affine, dots, m);          \
        else                                                                                    \
            intPixelPass<n, false, false, kUncalibrated>(px, rowData, stride, affine, dots, m); \
        return;
    switch (rows) {
        SPECTRAMAP_INT_GROUP(1)
        SPECTRAMAP_INT_GROUP(2)
        SPECTRAMAP_INT_GROUP(3)
        SPECTRAMAP_INT_GROUP(4)
        SPECTRAMAP_INT_GROUP(5)
        SPECTRAMAP_INT_GROUP(6)
        SPECTRAMAP_INT_GROUP(7)
        SPECTRAMAP_INT_GROUP(8)
        default:
            return;
    }
#undef SPECTRAMAP_INT_GROUP
}

template <bool kSum, IntCalibration kCalib>
void runIntKernel(const IntDotKernelArgs& a) {
    IntPixel px;
    px.fullVectors = a.bands / kWordLanes;
    px.tail = a.bands % kWordLanes;
    short maskWords[kWordLanes];
    for (int i = 0; i < kWordLanes; ++i) maskWords[i] = i < px.tail ? static_cast<short>(-1) : short{0};
    px.tailMask = loadWords(maskWords);
    const IntAffine affine{a.affineScale, a.affineShift};
    const std::size_t bands = static_cast<std::size_t>(a.bands);
    for (std::size_t i = 0; i < a.pixelCount; ++i) {
        px.samples = a.pixels + i * bands;
        px.overRead = (a.pixelCount - 1 - i) * bands >= static_cast<std::size_t>(kWordLanes - px.tail);
        std::int32_t* dots = a.dots + static_cast<std::size_t>(a.rowCount) * i;
        for (int c = 0; c < a.rowCount; c += kIntRowsPerPass) {
            const int n = a.rowCount - c < kIntRowsPerPass ? a.rowCount - c : kIntRowsPerPass;
            const IntMoments m{a.sumSq + i, kSum ? a.sum + i : nullptr,
                               kCalib != kUncalibrated ? a.calibratedSumSq + i : nullptr,
                               kCalib == kCalibratedWithSum ? a.calibratedSum + i : nullptr};
            intGroupPassFor<kSum, kCalib>(n, c == 0, px, a.rows + static_cast<std::size_t>(c) * a.bandsPadded,
                                          a.bandsPadded, affine, dots + c, m);
        }
    }
}

void intDotKernelEntry(const IntDotKernelArgs& a) {
    // A calibration's sum y replaces sum x (SCM), which only centred the uncalibrated rows.
    if (a.affineScale && a.withSum)
        runIntKernel<false, kCalibratedWithSum>(a);
    else if (a.affineScale)
        runIntKernel<false, kCalibrated>(a);
    else if (a.withSum)
        runIntKernel<true, kUncalibrated>(a);
    else
        runIntKernel<false, kUncalibrated>(a);
}
