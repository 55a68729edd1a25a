# libFuzzer targets: clang only. The top-level CMakeLists.txt adds this directory when CHASSIS_BUILD_FUZZ is on:
#   option(CHASSIS_BUILD_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
#   if(CHASSIS_BUILD_FUZZ)
#     add_subdirectory(fuzz)
#   endif()
# Configure, build and run:
#   cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCHASSIS_BUILD_FUZZ=ON \
#         -DCHASSIS_BUILD_TESTS=OFF -DCHASSIS_BUILD_APPS=OFF -DCHASSIS_BUILD_BENCH=OFF
#   cmake --build build-fuzz --target chassis_tir_reader_fuzz
#   ./build-fuzz/fuzz/chassis_tir_reader_fuzz -max_total_time=300 -max_len=30000 fuzz/corpus data/tyres
#
# The target compiles the sources it exercises (the core domain, the .tir reader and the Magic Formula) into its
# own instrumented library, so that the fuzzer sees their coverage and sanitizers check them, independently of
# how the rest of the library builds under clang.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "CHASSIS_BUILD_FUZZ needs clang for libFuzzer: configure with -DCMAKE_CXX_COMPILER=clang++ "
                      "(the g++ test build replays the corpus instead: tests/tyre/tir_reader_fuzz_replay_test.cpp)")
endif()

set(chassis_fuzz_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
file(GLOB chassis_fuzz_sources CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/src/core/*.cpp
     ${PROJECT_SOURCE_DIR}/src/tyre/tir_file.cpp
     ${PROJECT_SOURCE_DIR}/src/tyre/tyre_model.cpp
     ${PROJECT_SOURCE_DIR}/src/tyre/magic_formula*.cpp)
# The AVX2 and AVX-512 copies of the batch kernel need their own flags (src/CMakeLists.txt); the fuzz library takes
# the portable kernel only (without CHASSIS_HAVE_AVX_KERNELS the dispatch never asks for the others).
list(FILTER chassis_fuzz_sources EXCLUDE REGEX "_avx[0-9]+\\.cpp$")
add_library(chassis_fuzz_tyre STATIC ${chassis_fuzz_sources})
target_include_directories(chassis_fuzz_tyre PUBLIC ${PROJECT_SOURCE_DIR}/include PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_features(chassis_fuzz_tyre PUBLIC cxx_std_20)
target_compile_options(chassis_fuzz_tyre PRIVATE -Wall -Wextra -Wpedantic -fsanitize=fuzzer-no-link ${chassis_fuzz_sanitizers})

add_executable(chassis_tir_reader_fuzz tir_reader_fuzz.cpp)
target_link_libraries(chassis_tir_reader_fuzz PRIVATE chassis_fuzz_tyre)
target_compile_options(chassis_tir_reader_fuzz PRIVATE -Wall -Wextra -Wpedantic -Werror -fsanitize=fuzzer
                       ${chassis_fuzz_sanitizers})
target_link_options(chassis_tir_reader_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
