#pragma once
// Internal: which instruction set this translation unit compiles the batch kernel for. The lockstep kernel
// (lanes.hpp, fast_math.hpp, magic_formula_equations.hpp) is compiled three times on x86-64: for the baseline
// (SSE2, vectors of two doubles), in magic_formula_kernel_avx2.cpp for AVX2 (vectors of four) and in
// magic_formula_kernel_avx512.cpp for AVX-512 (vectors of eight); magic_formula_kernel.cpp chooses by the
// processor at run time. Everything a copy defines lives in an inline namespace named after its instruction
// set, so no two copies share a symbol: a function compiled with AVX2 instructions cannot be picked by the
// linker for the baseline copy.
//
// Every copy is compiled without floating-point contraction (-ffp-contract=off for the AVX files; the
// baseline has no fused multiply-add), so all perform the same IEEE operations in the same order and give the
// same bits: a batch result does not depend on the machine it ran on (magic_formula_isa_test.cpp).

// x86-64 builds with GCC or clang have the AVX copies (src/CMakeLists.txt compiles them on the same
// condition).
#if defined(__x86_64__) && defined(__GNUC__)
#define CHASSIS_HAVE_AVX_KERNELS 1
#endif

#if defined(CHASSIS_KERNEL_AVX512)
#if !defined(__AVX512F__) || !defined(__AVX512DQ__)
#error "magic_formula_kernel_avx512.cpp must be compiled with -mavx512f -mavx512dq"
#endif
#define CHASSIS_KERNEL_ISA avx512
#define CHASSIS_LANE_BYTES 64
#elif defined(CHASSIS_KERNEL_AVX2)
#if !defined(__AVX2__)
#error "magic_formula_kernel_avx2.cpp must be compiled with -mavx2"
#endif
#define CHASSIS_KERNEL_ISA avx2
#define CHASSIS_LANE_BYTES 32
#else
#define CHASSIS_KERNEL_ISA baseline
#define CHASSIS_LANE_BYTES 16
#endif
