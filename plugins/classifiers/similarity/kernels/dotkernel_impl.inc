// Body of the dot-product kernel, included by dotkernel_{generic,avx2,avx512}.cpp inside a namespace of their
// own so each instruction set gets private copies. Only builtins and plain loops here: a std:: template
// instantiated in an AVX-512 translation unit could be picked by the linker for baseline code.
//
// Expects: DotKernelArgs, kBandBlock, kSidEpsilon and SampleType visible.
//
// Per pixel, per block of 16 bands: convert the samples to floats once, then one FMA per reference row into
// that row's accumulator; at the end a shuffle tree reduces the accumulators (8 in 24 vector operations).
// Row counts are template parameters, so every pass does exactly the FMAs its classes need.

// Lanes per vector: 16 with AVX-512, 8 with AVX2, 4 on baseline SSE2. Bands stay padded to kBandBlock (16),
// a multiple of every lane count, so the reference rows are the same for all three. Wider blocks than the
// registers made GCC spill nearly every accumulator (AVX2 ran 8x slower than AVX-512 before this).
#if defined(__AVX512F__)
constexpr int kLanes = 16;
#elif defined(__AVX2__)
constexpr int kLanes = 8;
#else
constexpr int kLanes = 4;
#endif

typedef float FloatBlock __attribute__((vector_size(kLanes * sizeof(float))));
typedef int IntBlock __attribute__((vector_size(kLanes * sizeof(int))));
typedef unsigned char U8Block __attribute__((vector_size(kLanes)));
typedef unsigned short U16Block __attribute__((vector_size(kLanes * 2)));
typedef short I16Block __attribute__((vector_size(kLanes * 2)));

template <typename T>
struct BlockOf;
template <>
struct BlockOf<unsigned char> {
    typedef U8Block type;
};
template <>
struct BlockOf<unsigned short> {
    typedef U16Block type;
};
template <>
struct BlockOf<short> {
    typedef I16Block type;
};
template <>
struct BlockOf<float> {
    typedef FloatBlock type;
};

// Integer samples widen with vpmovzx/vpmovsx and convert with vcvtdq2ps. GCC scalarises
// __builtin_convertvector from bytes, so the x86 paths use intrinsics (static inline: no linkage issue).
template <typename T>
inline FloatBlock loadBlock(const T* p) {
    if constexpr (sizeof(T) == 4) {
        FloatBlock v;
        __builtin_memcpy(&v, p, sizeof v);
        return v;
    } else {
#if defined(__AVX512F__)
        __m512i wide;
        if constexpr (sizeof(T) == 1) {
            wide = _mm512_cvtepu8_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)));
        } else if constexpr (static_cast<T>(-1) > 0) {
            wide = _mm512_cvtepu16_epi32(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(p)));
        } else {
            wide = _mm512_cvtepi16_epi32(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(p)));
        }
        return (FloatBlock)_mm512_cvtepi32_ps(wide);
#elif defined(__AVX2__)
        __m256i wide;
        if constexpr (sizeof(T) == 1) {
            wide = _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p)));
        } else if constexpr (static_cast<T>(-1) > 0) {
            wide = _mm256_cvtepu16_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)));
        } else {
            wide = _mm256_cvtepi16_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)));
        }
        return (FloatBlock)_mm256_cvtepi32_ps(wide);
#else
        typename BlockOf<T>::type v;
        __builtin_memcpy(&v, p, sizeof v);
        return __builtin_convertvector(__builtin_convertvector(v, IntBlock), FloatBlock);
#endif
    }
}

// The last, partial block, zero-filled so nothing past the spectrum is read: a masked load with AVX-512, a
// copy elsewhere.
template <typename T>
inline FloatBlock loadTail(const T* p, int count) {
#if defined(__AVX512F__) && defined(__AVX512BW__) && defined(__AVX512VL__)
    const __mmask16 mask = static_cast<__mmask16>((1u << count) - 1);
    if constexpr (sizeof(T) == 4) {
        return (FloatBlock)_mm512_maskz_loadu_ps(mask, p);
    } else if constexpr (sizeof(T) == 1) {
        return (FloatBlock)_mm512_cvtepi32_ps(_mm512_cvtepu8_epi32(_mm_maskz_loadu_epi8(mask, p)));
    } else if constexpr (static_cast<T>(-1) > 0) {
        return (FloatBlock)_mm512_cvtepi32_ps(_mm512_cvtepu16_epi32(_mm256_maskz_loadu_epi16(mask, p)));
    } else {
        return (FloatBlock)_mm512_cvtepi32_ps(_mm512_cvtepi16_epi32(_mm256_maskz_loadu_epi16(mask, p)));
    }
#endif
    T tmp[kLanes];
    for (int i = 0; i < kLanes; ++i) tmp[i] = i < count ? p[i] : T(0);
    return loadBlock(tmp);
}

// Natural log for x >= ~1e-30, vectorised: x = m 2^e with m in [sqrt(1/2), sqrt(2)), log m from the atanh
// series in s = (m - 1) / (m + 1), |s| <= 0.172, to 1e-9 relative (beyond float precision). (Fewer operations
// than the division-free Cephes polynomial, which measured slower here.)
inline FloatBlock vectorLog(FloatBlock x) {
    IntBlock bits = (IntBlock)x;
    IntBlock exponent = ((bits >> 23) & 0xff) - 127;
    FloatBlock m = (FloatBlock)((bits & 0x007fffff) | 0x3f800000);  // [1, 2)
    const IntBlock large = m > 1.41421356f;
    m = large ? m * 0.5f : m;
    exponent = large ? exponent + 1 : exponent;
    const FloatBlock s = (m - 1.0f) / (m + 1.0f);
    const FloatBlock s2 = s * s;
    const FloatBlock series =
        2.0f + s2 * (0.666666667f + s2 * (0.4f + s2 * (0.285714286f + s2 * 0.222222222f)));
    return __builtin_convertvector(exponent, FloatBlock) * 0.693147181f + s * series;
}

// log(max(v, eps)) of uint8 samples. With AVX-512, without memory: an integer v in 1..255 is exactly
// 2^e (1 + j/128) with j its float mantissa's top 7 bits, so log v = e ln 2 + log(1 + j/128), the second term
// from a 128-entry table held in eight registers (four permutes and three blends: 2.2x faster than the
// 16-lane gather on this machine's SID); v = 0 takes log eps. AVX2 gathers from the 256-entry table, baseline
// reads it lane by lane.
#if defined(__AVX512F__) && defined(__AVX512BW__) && defined(__AVX512VL__)
struct ByteLogTable {
    __m512 part[8];  // log(1 + j/128) for j = 0..127, 16 per register
    __m512 logEps;
};
// From the 256-entry table by value: log(1 + j/128) = log(128 + j) - log 128.
inline ByteLogTable makeByteLogTable(const float* byValue, float*) {
    ByteLogTable t;
    float mantissaLogs[128];
    for (int j = 0; j < 128; ++j) mantissaLogs[j] = byValue[128 + j] - byValue[128];
    for (int i = 0; i < 8; ++i) t.part[i] = _mm512_loadu_ps(mantissaLogs + 16 * i);
    t.logEps = _mm512_set1_ps(byValue[0]);
    return t;
}
// x: the samples already converted (exact integers 0..255; lanes past the spectrum are 0 and take log eps,
// which their zero weights cancel). getexp gives the exponent in one operation; the mantissa's top 7 bits
// index the table.
inline FloatBlock tableLog(FloatBlock x, const ByteLogTable& t) {
    const __m512 xs = (__m512)x;
    const __m512i j =
        _mm512_and_si512(_mm512_srli_epi32(_mm512_castps_si512(xs), 16), _mm512_set1_epi32(0x7f));
    const __m512 exponent = _mm512_getexp_ps(xs);
    const __m512 low = _mm512_permutex2var_ps(t.part[0], j, t.part[1]);  // j & 31 picks from 0..31
    const __m512 mid1 = _mm512_permutex2var_ps(t.part[2], j, t.part[3]);
    const __m512 mid2 = _mm512_permutex2var_ps(t.part[4], j, t.part[5]);
    const __m512 high = _mm512_permutex2var_ps(t.part[6], j, t.part[7]);
    const __mmask16 bit5 = _mm512_test_epi32_mask(j, _mm512_set1_epi32(32));
    const __mmask16 bit6 = _mm512_test_epi32_mask(j, _mm512_set1_epi32(64));
    const __m512 lower = _mm512_mask_blend_ps(bit5, low, mid1);
    const __m512 upper = _mm512_mask_blend_ps(bit5, mid2, high);
    const __m512 mantissaLog = _mm512_mask_blend_ps(bit6, lower, upper);
    const __m512 result = _mm512_fmadd_ps(exponent, _mm512_set1_ps(0.693147181f), mantissaLog);
    const __mmask16 zero = _mm512_cmp_ps_mask(xs, _mm512_setzero_ps(), _CMP_EQ_OQ);
    return (FloatBlock)_mm512_mask_mov_ps(result, zero, t.logEps);
}
#else
struct ByteLogTable {
    const float* byValue;  // 256 entries
    // bandsPadded floats or null: a pixel's logs, gathered by its first pass and read back by the others
    // (SID with more classes than one pass holds; the gather is most of SID's cost on AVX2).
    float* pixelLogs;
};
inline ByteLogTable makeByteLogTable(const float* byValue, float* pixelLogs) {
    return ByteLogTable{byValue, pixelLogs};
}
inline FloatBlock tableLog(const unsigned char* p, bool partial, int count, const ByteLogTable& t) {
    FloatBlock out = {};
#if defined(__AVX2__)
    if (!partial)
        return (FloatBlock)_mm256_i32gather_ps(
            t.byValue, _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p))), 4);
#endif
    for (int i = 0; i < (partial ? count : kLanes); ++i) out[i] = t.byValue[p[i]];
    return out;
}
#endif

// The sums of up to 16 accumulators, sums.lane[i] = sum of acc[i]'s lanes, by shuffle trees: with 16 lanes,
// 8 accumulators in 24 vector operations and 16 in 45; narrower vectors reduce in groups of their lane count.
// Unused accumulators must be zero.
struct Sums {
    float lane[16];
};

#if defined(__AVX512F__)
template <typename V>
inline V pairStep1(V a, V b) {
    return __builtin_shufflevector(a, b, 0, 1, 2, 3, 4, 5, 6, 7, 16, 17, 18, 19, 20, 21, 22, 23) +
           __builtin_shufflevector(a, b, 8, 9, 10, 11, 12, 13, 14, 15, 24, 25, 26, 27, 28, 29, 30, 31);
}
template <typename V>
inline V pairStep2(V a, V b) {
    return __builtin_shufflevector(a, b, 0, 1, 2, 3, 8, 9, 10, 11, 16, 17, 18, 19, 24, 25, 26, 27) +
           __builtin_shufflevector(a, b, 4, 5, 6, 7, 12, 13, 14, 15, 20, 21, 22, 23, 28, 29, 30, 31);
}
template <typename V>
inline V pairStep3(V a, V b) {
    return __builtin_shufflevector(a, b, 0, 1, 4, 5, 8, 9, 12, 13, 16, 17, 20, 21, 24, 25, 28, 29) +
           __builtin_shufflevector(a, b, 2, 3, 6, 7, 10, 11, 14, 15, 18, 19, 22, 23, 26, 27, 30, 31);
}
template <typename V>
inline V pairStep4(V a, V b) {
    return __builtin_shufflevector(a, b, 0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30) +
           __builtin_shufflevector(a, b, 1, 3, 5, 7, 9, 11, 13, 15, 17, 19, 21, 23, 25, 27, 29, 31);
}

template <int kSlots>
inline Sums reduceAccumulators(const FloatBlock* acc) {
    FloatBlock result;
    if constexpr (kSlots == 8) {
        const FloatBlock l2a = pairStep2(pairStep1(acc[0], acc[1]), pairStep1(acc[2], acc[3]));
        const FloatBlock l2b = pairStep2(pairStep1(acc[4], acc[5]), pairStep1(acc[6], acc[7]));
        const FloatBlock l3 = pairStep3(l2a, l2b);
        result = pairStep4(l3, l3);  // lanes 0-7 (and 8-15 again)
    } else {
        FloatBlock l2[4];
        for (int i = 0; i < 4; ++i)
            l2[i] =
                pairStep2(pairStep1(acc[4 * i], acc[4 * i + 1]), pairStep1(acc[4 * i + 2], acc[4 * i + 3]));
        result = pairStep4(pairStep3(l2[0], l2[1]), pairStep3(l2[2], l2[3]));
    }
    Sums sums;
    __builtin_memcpy(sums.lane, &result, sizeof result);
    return sums;
}
#elif defined(__AVX2__)
// 8 lanes: three halving steps take 8 accumulators to one vector, lane i holding accumulator kOrder[i].
template <typename V>
inline V halveStep1(V a, V b) {
    return __builtin_shufflevector(a, b, 0, 1, 2, 3, 8, 9, 10, 11) +
           __builtin_shufflevector(a, b, 4, 5, 6, 7, 12, 13, 14, 15);
}
template <typename V>
inline V halveStep2(V a, V b) {
    return __builtin_shufflevector(a, b, 0, 1, 8, 9, 4, 5, 12, 13) +
           __builtin_shufflevector(a, b, 2, 3, 10, 11, 6, 7, 14, 15);
}
template <typename V>
inline V halveStep3(V a, V b) {
    return __builtin_shufflevector(a, b, 0, 8, 2, 10, 4, 12, 6, 14) +
           __builtin_shufflevector(a, b, 1, 9, 3, 11, 5, 13, 7, 15);
}

template <int kSlots>
inline Sums reduceAccumulators(const FloatBlock* acc) {
    // Inputs in the order (0, 4, 2, 6, 1, 5, 3, 7) come out in lanes 0..7.
    Sums sums;
    for (int g = 0; g < kSlots; g += 8) {
        const FloatBlock* a = acc + g;
        const FloatBlock low = halveStep2(halveStep1(a[0], a[4]), halveStep1(a[2], a[6]));
        const FloatBlock high = halveStep2(halveStep1(a[1], a[5]), halveStep1(a[3], a[7]));
        const FloatBlock all = halveStep3(low, high);
        __builtin_memcpy(sums.lane + g, &all, sizeof all);
    }
    return sums;
}
#else
template <int kSlots>
inline Sums reduceAccumulators(const FloatBlock* acc) {
    Sums sums;
    for (int g = 0; g < kSlots; g += 4) {
        const FloatBlock* a = acc + g;
        const FloatBlock ab =
            __builtin_shufflevector(a[0], a[1], 0, 1, 4, 5) + __builtin_shufflevector(a[0], a[1], 2, 3, 6, 7);
        const FloatBlock cd =
            __builtin_shufflevector(a[2], a[3], 0, 1, 4, 5) + __builtin_shufflevector(a[2], a[3], 2, 3, 6, 7);
        const FloatBlock all =
            __builtin_shufflevector(ab, cd, 0, 2, 4, 6) + __builtin_shufflevector(ab, cd, 1, 3, 5, 7);
        __builtin_memcpy(sums.lane + g, &all, sizeof all);
    }
    return sums;
}
#endif

// How a pass treats the samples. kPlain (SAM, Euclidean): x, moments {sum x^2}. kCentred (SCM): x - x[0],
// moments {sum, sum of squares, raw sum of squares}. kClipped (SID): c(x) = max(x, eps) dotted with the
// linear rows and log c(x) with the log rows, moments {sum c(x), sum c(x) log c(x), raw sum of squares}.
// kPlainSum (SCM on integer cubes): x, moments {sum, sum of squares}; integer sums are exact in float up to
// 2^24, so the shift of kCentred (there for float cubes) is not needed.
enum PassMode { kPlain, kPlainSum, kCentred, kClipped };

// SID on uint8: samples are >= 0 integers, so c(x) = x but for zeros (eps, which changes sums by ~1e-12): the
// clip, the tail mask and the raw sum of squares are dropped, and sum x tells all-zero pixels (it is 0 only
// for them). Their logs come from a table.
// kAffine: the samples are calibrated in registers (DotKernelArgs::affineScale): no longer integers, so
// byte SID takes computed logarithms, and kPlain adds the raw sum of squares (the calibrated one no longer
// tells an all-zero pixel).
template <typename T, PassMode kMode, bool kAffine>
constexpr bool byteSid() {
    return kMode == kClipped && sizeof(T) == 1 && !kAffine;
}

template <typename T, PassMode kMode, bool kAffine>
constexpr int momentCount() {
    if (kMode == kPlain) return kAffine ? 2 : 1;
    return kMode == kPlainSum ? 2 : byteSid<T, kMode, kAffine>() ? 2 : 3;
}

// What a pass needs beside the rows: the calibration's scale and shift (null without one), and for SID with
// computed logarithms and more classes than one pass holds, bandsPadded floats where the first pass leaves a
// pixel's logs for the later ones (null: each pass computes them).
struct Affine {
    const float* scale;
    const float* shift;
    float* logCache;
    const float* bandLogs;  // DotKernelArgs::bandLogTable (null: none)
};

// log c(a_b v + c_b) of a block of uint8 samples from the per-band table (DotKernelArgs::bandLogTable); 0 past
// the spectrum. AVX2 gathers; the AVX-512 build computes its logarithms instead (its byte table is held in
// registers, not gathered).
inline FloatBlock bandTableLog(const unsigned char* p, int firstBand, bool partial, int count,
                               const float* table) {
    const float* block = table + static_cast<long>(firstBand) * 256;
    FloatBlock out = {};
#if defined(__AVX2__) && !defined(__AVX512F__)
    if (!partial) {
        const __m256i lane256 = _mm256_setr_epi32(0, 256, 512, 768, 1024, 1280, 1536, 1792);
        const __m256i index = _mm256_add_epi32(
            _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p))), lane256);
        return (FloatBlock)_mm256_i32gather_ps(block, index, 4);
    }
#endif
    for (int i = 0; i < (partial ? count : kLanes); ++i) out[i] = block[i * 256 + p[i]];
    return out;
}

// Whether a pass takes the logarithms of calibrated uint8 samples from the per-band table.
template <typename T, bool kAffine>
constexpr bool bandTableSid() {
#if defined(__AVX512F__)
    return false;
#else
    return kAffine && sizeof(T) == 1;
#endif
}

// One pass over a pixel's blocks: kLin linear rows, kLog log rows (kClipped only), and with kMoments the
// moment accumulators after them. Returns the sums as lanes [linear..., log..., moments...].
template <typename T, PassMode kMode, bool kAffine, int kLin, int kLog, bool kMoments>
inline Sums pixelPass(const T* pixel, int fullBlocks, int tail, const float* linRows, const float* logRows,
                      int stride, FloatBlock tailMask, const ByteLogTable& logTable, const Affine& affine) {
    constexpr int kAcc = kLin + kLog + (kMoments ? momentCount<T, kMode, kAffine>() : 0);
    constexpr bool kByteSid = byteSid<T, kMode, kAffine>();
    constexpr int kSlots = kAcc <= 8 ? 8 : 16;
    static_assert(kAcc <= 16, "too many accumulators for one pass");
    FloatBlock acc[kSlots];
#pragma GCC unroll 16
    for (int r = 0; r < kSlots; ++r) acc[r] = FloatBlock{};
    // SCM's shift: the first band of what is classified (calibrated, with a calibration).
    const float first = kAffine ? affine.scale[0] * static_cast<float>(pixel[0]) + affine.shift[0]
                                : static_cast<float>(pixel[0]);
    const FloatBlock shift = FloatBlock{} + (kMode == kCentred ? first : 0.0f);
    const int blocks = fullBlocks + (tail ? 1 : 0);
    for (int k = 0; k < blocks; ++k) {
        const bool partial = k == fullBlocks;
        FloatBlock x = partial ? loadTail(pixel + k * kLanes, tail) : loadBlock(pixel + k * kLanes);
        const FloatBlock raw = x;
        if constexpr (kAffine) {
            FloatBlock a, c;  // zero past the bands: padding lanes stay 0
            __builtin_memcpy(&a, affine.scale + k * kLanes, sizeof a);
            __builtin_memcpy(&c, affine.shift + k * kLanes, sizeof c);
            x = x * a + c;
        }
        if (kMode == kClipped && !kByteSid) x = x > kSidEpsilon ? x : FloatBlock{} + kSidEpsilon;
        if (kMode == kCentred) x -= shift;
        if (kMode != kPlain && !kByteSid && partial) x *= tailMask;  // padding lanes must contribute nothing
        FloatBlock lx = {};
        if (kMode == kClipped && (kLog > 0 || kMoments)) {
            if constexpr (kByteSid) {
#if defined(__AVX512F__) && defined(__AVX512BW__) && defined(__AVX512VL__)
                lx = tableLog(x, logTable);
#else
                if (kMoments || !logTable.pixelLogs) {
                    lx = tableLog(reinterpret_cast<const unsigned char*>(pixel) + k * kLanes, partial, tail,
                                  logTable);
                    if (logTable.pixelLogs) __builtin_memcpy(logTable.pixelLogs + k * kLanes, &lx, sizeof lx);
                } else {
                    __builtin_memcpy(&lx, logTable.pixelLogs + k * kLanes, sizeof lx);
                }
#endif
            } else if (kMoments || !affine.logCache) {
                if (bandTableSid<T, kAffine>() && affine.bandLogs) {
                    lx = bandTableLog(reinterpret_cast<const unsigned char*>(pixel) + k * kLanes, k * kLanes,
                                      partial, tail, affine.bandLogs);
                } else {
                    lx = vectorLog(x > 0.0f ? x : FloatBlock{} + 1.0f);
                    if (partial) lx *= tailMask;
                }
                if (affine.logCache) __builtin_memcpy(affine.logCache + k * kLanes, &lx, sizeof lx);
            } else {
                __builtin_memcpy(&lx, affine.logCache + k * kLanes, sizeof lx);
            }
        }
        const float* wl = linRows + k * kLanes;
#pragma GCC unroll 16
        for (int r = 0; r < kLin; ++r) {
            FloatBlock w;
            __builtin_memcpy(&w, wl + r * stride, sizeof w);
            acc[r] += x * w;
        }
        if (kLog > 0) {
            const float* wg = logRows + k * kLanes;
#pragma GCC unroll 16
            for (int r = 0; r < kLog; ++r) {
                FloatBlock w;
                __builtin_memcpy(&w, wg + r * stride, sizeof w);
                acc[kLin + r] += lx * w;
            }
        }
        if (kMoments) {
            constexpr int m = kLin + kLog;
            if (kMode == kPlain) {
                acc[m] += x * x;
                if (kAffine) acc[m + 1] += raw * raw;
            } else if (kMode == kPlainSum) {
                acc[m] += x;
                acc[m + 1] += x * x;
            } else if (kMode == kCentred) {
                acc[m] += x;
                acc[m + 1] += x * x;
                acc[m + 2] += raw * raw;
            } else {
                acc[m] += x;
                acc[m + 1] += x * lx;
                if (!kByteSid) acc[m + 2] += raw * raw;
            }
        }
    }
    return reduceAccumulators<kSlots>(acc);
}

// Writes the moments of a first pass into m[0..3] = sum, sum of squares, sum x log x, raw sum of squares.
template <typename T, PassMode kMode, bool kAffine>
inline void storeMoments(const Sums& sums, int at, double* m) {
    if (kMode == kPlain) {
        m[0] = 0;
        m[1] = sums.lane[at];
        m[2] = 0;
        m[3] = kAffine ? sums.lane[at + 1] : sums.lane[at];
    } else if (kMode == kPlainSum) {
        m[0] = sums.lane[at];
        m[1] = m[3] = sums.lane[at + 1];
        m[2] = 0;
    } else if (kMode == kCentred) {
        m[0] = sums.lane[at];
        m[1] = sums.lane[at + 1];
        m[2] = 0;
        m[3] = sums.lane[at + 2];
    } else {
        m[0] = sums.lane[at];
        m[1] = 0;
        m[2] = sums.lane[at + 1];
        m[3] = byteSid<T, kMode, kAffine>() ? sums.lane[at] : sums.lane[at + 2];
    }
}

// Passes over groups of rows. Plain and centred modes: up to 8 linear rows per pass, so a pass with the
// moments fits 8 accumulators when there are few classes. Clipped (SID): up to 6 classes per pass, each with
// its linear and its log row.
template <PassMode kMode>
constexpr int classesPerPass() {
    // SID: 6 classes (12 rows + 2 moments in 16 accumulators) where there are 32 registers, 4 with 16.
    return kMode == kClipped ? (kLanes == 16 ? 6 : 4) : 8;
}

template <typename T, PassMode kMode, bool kAffine, int kClasses>
inline void groupPass(bool first, const T* pixel, int fullBlocks, int tail, const float* linRows,
                      const float* logRows, int stride, FloatBlock tailMask, const ByteLogTable& logTable,
                      const Affine& affine, float* linOut, float* logOut, double* m) {
    constexpr int kLog = kMode == kClipped ? kClasses : 0;
    Sums sums;
    if (first)
        sums = pixelPass<T, kMode, kAffine, kClasses, kLog, true>(pixel, fullBlocks, tail, linRows, logRows,
                                                                  stride, tailMask, logTable, affine);
    else
        sums = pixelPass<T, kMode, kAffine, kClasses, kLog, false>(pixel, fullBlocks, tail, linRows, logRows,
                                                                   stride, tailMask, logTable, affine);
    for (int j = 0; j < kClasses; ++j) linOut[j] = sums.lane[j];
    for (int j = 0; j < kLog; ++j) logOut[j] = sums.lane[kClasses + j];
    if (first) storeMoments<T, kMode, kAffine>(sums, kClasses + kLog, m);
}

template <typename T, PassMode kMode, bool kAffine>
void groupPassFor(int classes, bool first, const T* pixel, int fullBlocks, int tail, const float* linRows,
                  const float* logRows, int stride, FloatBlock tailMask, const ByteLogTable& logTable,
                  const Affine& affine, float* linOut, float* logOut, double* m) {
#define SPECTRAMAP_GROUP(n)                                                                               \
    case n:                                                                                               \
        groupPass<T, kMode, kAffine, (n <= classesPerPass<kMode>() ? n : 1)>(                             \
            first, pixel, fullBlocks, tail, linRows, logRows, stride, tailMask, logTable, affine, linOut, \
            logOut, m);                                                                                   \
        return;
    switch (classes) {
        SPECTRAMAP_GROUP(1)
        SPECTRAMAP_GROUP(2)
        SPECTRAMAP_GROUP(3)
        SPECTRAMAP_GROUP(4)
        SPECTRAMAP_GROUP(5)
        SPECTRAMAP_GROUP(6)
        SPECTRAMAP_GROUP(7)
        SPECTRAMAP_GROUP(8)
        default:
            return;
    }
#undef SPECTRAMAP_GROUP
}

template <typename T, PassMode kMode, bool kAffine>
void runKernelMode(const DotKernelArgs& a) {
    const int fullBlocks = a.bands / kLanes;
    const int tail = a.bands % kLanes;
    const int classes = a.linearRowCount;
    const int rowsOut = a.linearRowCount + a.logRowCount;
    constexpr int kPerPass = classesPerPass<kMode>();
    FloatBlock tailMask;
    for (int i = 0; i < kLanes; ++i) tailMask[i] = i < tail ? 1.0f : 0.0f;
    const T* pixel = static_cast<const T*>(a.pixels);
    const bool cacheLogs = kMode == kClipped && !byteSid<T, kMode, kAffine>() && classes > kPerPass;
    const Affine affine{a.affineScale, a.affineShift, cacheLogs ? a.logScratch : nullptr, a.bandLogTable};
    ByteLogTable byteLogs{};
    if (byteSid<T, kMode, kAffine>())
        byteLogs = makeByteLogTable(a.logTable, classes > kPerPass ? a.logScratch : nullptr);
    for (std::size_t i = 0; i < a.pixelCount; ++i, pixel += a.bands) {
        float* out = a.dots + static_cast<std::size_t>(rowsOut) * i;
        double* m = a.moments + 4 * i;
        for (int c = 0; c < classes; c += kPerPass) {
            const int n = classes - c < kPerPass ? classes - c : kPerPass;
            const std::size_t offset = static_cast<std::size_t>(c) * a.bandsPadded;
            groupPassFor<T, kMode, kAffine>(n, c == 0, pixel, fullBlocks, tail, a.linearRows + offset,
                                            a.logRows ? a.logRows + offset : nullptr, a.bandsPadded, tailMask,
                                            byteLogs, affine, out + c, out + classes + c, m);
        }
    }
}

template <typename T, bool kAffine>
void runKernelAffine(const DotKernelArgs& a) {
    if (a.clipForLog)
        runKernelMode<T, kClipped, kAffine>(a);
    else if (a.centreOnFirstBand) {
        // Float samples shift by the first band; so do calibrated ones (their sums are not integers).
        if constexpr (sizeof(T) == 4 || kAffine)
            runKernelMode<T, kCentred, kAffine>(a);
        else
            runKernelMode<T, kPlainSum, kAffine>(a);
    } else
        runKernelMode<T, kPlain, kAffine>(a);
}

template <typename T>
void runKernel(const DotKernelArgs& a) {
    if (a.affineScale)
        runKernelAffine<T, true>(a);
    else
        runKernelAffine<T, false>(a);
}

void dotKernelEntry(const DotKernelArgs& a) {
    switch (a.sampleType) {
        case SampleType::UInt8:
            runKernel<unsigned char>(a);
            return;
        case SampleType::UInt16:
            runKernel<unsigned short>(a);
            return;
        case SampleType::Int16:
            runKernel<short>(a);
            return;
        case SampleType::Float32:
            runKernel<float>(a);
            return;
    }
}
