#pragma once
// MONOSCAN_AVX2_CLONES before a function with plain loops: on x86-64 ELF targets GCC (and Clang)
// compile it twice, for the build's baseline (SSE2) and for AVX2, and the loader picks the clone
// the CPU runs (function multiversioning). The build itself targets the baseline, so that the
// binaries run on any x86-64; the few row kernels where wider vectors pay use this. Both clones
// come from the same source, so they compute the same values; the tests run the one this
// machine picks.
#if defined(__x86_64__) && defined(__GNUC__) && defined(__ELF__)
#define MONOSCAN_AVX2_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define MONOSCAN_AVX2_CLONES
#endif
