// eval_batch's lane count, from the compiler's target macros: 16 floats
// with AVX-512, 8 with AVX, 4 otherwise (SSE, NEON); 1, a plain float,
// without GCC/Clang vector extensions or with BRDF_SCALAR_BATCH defined.
#ifndef BRDF_DETAIL_LANES
#if defined(BRDF_SCALAR_BATCH) || !(defined(__GNUC__) || defined(__clang__))
#define BRDF_DETAIL_LANES 1
#elif defined(__AVX512F__)
#define BRDF_DETAIL_LANES 16
#elif defined(__AVX__)
#define BRDF_DETAIL_LANES 8
#else
#define BRDF_DETAIL_LANES 4
#endif
#endif
#include <type_traits>
#include <utility>
#if !defined(BRDF_BATCH_KEEP_DENORMALS) && (defined(__SSE__) || defined(_M_X64))
#include <xmmintrin.h> // eval_batch's flush-to-zero mode
#endif
#if defined(__SSE2__) || defined(_M_X64)
#include <emmintrin.h> // the scalar square root without errno
#endif
#if BRDF_DETAIL_LANES > 1 && (defined(__x86_64__) || defined(__i386__))
#include <immintrin.h>
#elif BRDF_DETAIL_LANES > 1 && defined(__aarch64__)
#include <arm_neon.h>
#endif
