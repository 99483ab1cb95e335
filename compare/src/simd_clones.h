// GLASSBENCH_SIMD_CLONES: compiles a function twice, for baseline x86-64 and for x86-64-v3 (AVX2),
// and picks one at load time by the CPU (GCC function multi-versioning). The compare module is
// built with -ffp-contract=off, so both versions do the same IEEE operations in the same order and
// give bitwise equal results; only the vector width differs. Internal to the compare module.
#pragma once

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__SANITIZE_ADDRESS__)
#define GLASSBENCH_SIMD_CLONES __attribute__((target_clones("default", "arch=x86-64-v3")))
#else
#define GLASSBENCH_SIMD_CLONES
#endif
