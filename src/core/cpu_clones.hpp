#pragma once
// Row kernels in two versions, for the build's baseline (plain x86-64: SSE2) and for AVX2, from
// one body. The build targets the baseline, so that the binaries run on any x86-64; the few
// row kernels where wider vectors pay are written as plain loops that GCC vectorises, and
//
//     MONOSCAN_AVX2_VERSIONS(name, (parameters), (arguments))
//
// after an always-inline `name_body(parameters)` defines, where it stands (an anonymous
// namespace, as the body's), `name`, which runs `name_avx2` (the body compiled for AVX2) when
// use_avx2() and `name_baseline` (the body as the build targets it) otherwise. Not GCC's
// target_clones, whose loader picks the version and never lets a test run the other one: with the
// environment variable MONOSCAN_NO_AVX2=1 the baseline runs everywhere, and the test suite runs the
// features and segment tests again that way (tests/features/CMakeLists.txt).

namespace monoscan::core {

/// True when the CPU has AVX2 and MONOSCAN_NO_AVX2 is unset (or empty, or "0"); read once per
/// process. False on other architectures.
bool use_avx2();

}  // namespace monoscan::core

#define MONOSCAN_ALWAYS_INLINE inline __attribute__((always_inline))

#if defined(__x86_64__) && defined(__GNUC__)
#define MONOSCAN_AVX2_VERSIONS(name, params, args)                                \
    __attribute__((target("avx2"))) void name##_avx2 params { name##_body args; } \
    void name##_baseline params { name##_body args; }                             \
    void name params {                                                            \
        if (::monoscan::core::use_avx2())                                         \
            name##_avx2 args;                                                     \
        else                                                                      \
            name##_baseline args;                                                 \
    }
#else
#define MONOSCAN_AVX2_VERSIONS(name, params, args) \
    void name params { name##_body args; }
#endif
