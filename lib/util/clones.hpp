#pragma once
// FOREHAND_AVX2_CLONES before a hot function builds it twice on x86-64, for AVX2 and for any
// x86-64, the loader picking one at start (GCC/Clang target_clones over an ifunc). Elsewhere
// (aarch64 onboard computers) it is nothing: one generic build, which the compiler vectorises
// for the target's own SIMD (NEON on aarch64). Both clones and the generic build give the same bits:
// no FMA is allowed anywhere (-ffp-contract=off in CMakeLists.txt), so every operation rounds as
// written whatever the instruction set.
#if defined(__x86_64__) && defined(__GNUC__) && defined(__ELF__)
#define FOREHAND_AVX2_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define FOREHAND_AVX2_CLONES
#endif
