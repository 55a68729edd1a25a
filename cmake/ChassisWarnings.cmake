# Warnings are errors for every Chassis target; the sanitizer build adds ASan and UBSan.
# chassis_set_options(target [UNINSTRUMENTED]): UNINSTRUMENTED links the sanitizer runtimes without instrumenting the
# target's own code. The CLI glue uses it: its compile time under ASan is the instrumentation of the CLI11 and
# nlohmann-json templates (three times its release time), while the library it drives stays instrumented, so the
# CLI end-to-end tests still run every analysis under the sanitizers.
function(chassis_set_options target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "UNINSTRUMENTED" "" "")
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror)
  # GCC 12 reports false -Wrestrict/-Wstringop-overflow positives inside libstdc++ string concatenation at -O2 and
  # above (GCC bug 105329); they point at std::string itself, not at our code.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict -Wno-stringop-overflow)
  endif()
  if(CHASSIS_SANITIZE)
    # GCC 12's flow-sensitive warnings report false positives on the instrumented -O1 code (e.g. -Wmaybe-uninitialized
    # inside std::optional::emplace); the release build keeps them as errors, so they are only relaxed here.
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized -Wno-array-bounds)
    if(NOT arg_UNINSTRUMENTED)
      target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-sanitize-recover=all
                                               -fno-omit-frame-pointer)
    endif()
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()
