// GLASSBENCH_SIMD_CLONES: compiles a function twice, for baseline x86-64 and for x86-64-v3 (AVX2),
// and picks one at load time by the CPU (GCC function multi-versioning). Every file that uses it is
// built with -ffp-contract=off (the compare module, scene's cube_map.cpp, raytrace's transport.cpp),
// so every version does the same IEEE operations in the same order and gives bitwise equal
// results; only the vector width and the fused multiply-adds written as std::fma (instructions on
// v3, libm calls on baseline) differ. GLASSBENCH_SIMD_CLONES_WIDE adds an x86-64-v4 (AVX-512)
// version, for loops measured faster with 512-bit vectors (the transport's scatter, whose file is
// built with -mprefer-vector-width=512). Shared by compare, the cube sampler and the reference
// transport; not part of the user-facing API.
#pragma once

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__SANITIZE_ADDRESS__)
#define GLASSBENCH_SIMD_CLONES __attribute__((target_clones("default", "arch=x86-64-v3")))
#define GLASSBENCH_SIMD_CLONES_WIDE __attribute__((target_clones("default", "arch=x86-64-v3", "arch=x86-64-v4")))
#else
#define GLASSBENCH_SIMD_CLONES
#define GLASSBENCH_SIMD_CLONES_WIDE
#endif
