# Optional instrumented builds (docs/testing.md).
# GLASSBENCH_SANITIZE: every target with AddressSanitizer + UndefinedBehaviorSanitizer; the first
# error aborts the process (-fno-sanitize-recover), so a finding can never pass as a warning.
# float-cast-overflow (a float out of the target integer's range, e.g. NaN to int) is UB that
# GCC's -fsanitize=undefined leaves out; clang's includes it.
if(GLASSBENCH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# GLASSBENCH_FUZZ: coverage instrumentation for libFuzzer on every target, with the same
# sanitizers; the fuzz_* executables link the libFuzzer driver (tests/fuzz/CMakeLists.txt).
if(GLASSBENCH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GLASSBENCH_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
