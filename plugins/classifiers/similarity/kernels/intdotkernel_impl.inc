// Body of the integer dot-product kernel for uint8 cubes (IntDotKernelArgs in dotkernel.h), included by
// dotkernel_{generic,avx2,avx512}.cpp beside dotkernel_impl.inc, in the same private namespace. Intrinsics and
// plain loops only (see dotkernel_impl.inc on why no std:: templates).
//
// Per pixel, per vector of bands: zero-extend the bytes to 16-bit words once, then one vpmaddwd (pmaddwd on
// baseline SSE2) per reference row and a 32-bit add into that row's accumulator. Every product and sum is
// exact: |q| <= intRowLimit(bands) keeps the largest possible sum inside int32. AVX2 and the AVX-512 build
// use 256-bit vectors (16 words: one kBandBlock); baseline x86-64 uses 128-bit SSE2 (8 words).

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

template <int kRows, bool kMoments, bool kSum>
inline void intPixelPass(const IntPixel& px, const short* rows, int stride, std::int32_t* dots,
                         std::int32_t* sumSq, std::int32_t* sum) {
    constexpr int kAcc = kRows + (kMoments ? (kSum ? 2 : 1) : 0);
    constexpr int kSlots = (kAcc + 3) / 4 * 4;
    WordVector acc[kSlots];
#pragma GCC unroll 12
    for (int r = 0; r < kSlots; ++r) acc[r] = zeroWords();
    // Two vectors per iteration: GCC then keeps the accumulators in place (one per iteration, it copied each).
#pragma GCC unroll 2
    for (int v = 0; v < px.fullVectors; ++v)
        accumulateWords<kRows, kMoments, kSum>(widenBytes(px.samples + v * kWordLanes), rows + v * kWordLanes,
                                               stride, acc);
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
        accumulateWords<kRows, kMoments, kSum>(andBits(x, px.tailMask), rows + at, stride, acc);
    }
    std::int32_t totals[kSlots];
#pragma GCC unroll 3
    for (int g = 0; g < kSlots; g += 4)
        _mm_storeu_si128(reinterpret_cast<__m128i*>(totals + g), reduceFour(acc + g));
    for (int r = 0; r < kRows; ++r) dots[r] = totals[r];
    if (kMoments) *sumSq = totals[kRows];
    if (kMoments && kSum) *sum = totals[kRows + 1];
}

constexpr int kIntRowsPerPass = 8;

template <bool kSum>
void intGroupPassFor(int rows, bool first, const IntPixel& px, const short* rowData, int stride,
                     std::int32_t* dots, std::int32_t* sumSq, std::int32_t* sum) {
#define SPECTRAMAP_INT_GROUP(n)                                                  \
    case n:                                                                      \
        if (first)                                                               \
            intPixelPass<n, true, kSum>(px, rowData, stride, dots, sumSq, sum);  \
        else                                                                     \
            intPixelPass<n, false, kSum>(px, rowData, stride, dots, sumSq, sum); \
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

template <bool kSum>
void runIntKernel(const IntDotKernelArgs& a) {
    IntPixel px;
    px.fullVectors = a.bands / kWordLanes;
    px.tail = a.bands % kWordLanes;
    short maskWords[kWordLanes];
    for (int i = 0; i < kWordLanes; ++i) maskWords[i] = i < px.tail ? static_cast<short>(-1) : short{0};
    px.tailMask = loadWords(maskWords);
    const std::size_t bands = static_cast<std::size_t>(a.bands);
    for (std::size_t i = 0; i < a.pixelCount; ++i) {
        px.samples = a.pixels + i * bands;
        px.overRead = (a.pixelCount - 1 - i) * bands >= static_cast<std::size_t>(kWordLanes - px.tail);
        std::int32_t* dots = a.dots + static_cast<std::size_t>(a.rowCount) * i;
        for (int c = 0; c < a.rowCount; c += kIntRowsPerPass) {
            const int n = a.rowCount - c < kIntRowsPerPass ? a.rowCount - c : kIntRowsPerPass;
            intGroupPassFor<kSum>(n, c == 0, px, a.rows + static_cast<std::size_t>(c) * a.bandsPadded,
                                  a.bandsPadded, dots + c, a.sumSq + i, kSum ? a.sum + i : nullptr);
        }
    }
}

void intDotKernelEntry(const IntDotKernelArgs& a) {
    if (a.withSum)
        runIntKernel<true>(a);
    else
        runIntKernel<false>(a);
}
