find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
file(GLOB report_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/report/*.cpp)

# The HTML pages inline Chart.js from Debian's libjs-chart.js (scripts/install-deps.sh), so that a page opens without
# a network. The file becomes one string literal in the build folder, rewritten only when the file changes.
set(CHASSIS_CHARTJS /usr/share/javascript/chart.js/chart.min.js CACHE FILEPATH "Chart.js (UMD build) to inline")
if(NOT EXISTS ${CHASSIS_CHARTJS})
  message(FATAL_ERROR "${CHASSIS_CHARTJS} not found: install Debian's libjs-chart.js (scripts/install-deps.sh)")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CHASSIS_CHARTJS})
file(READ ${CHASSIS_CHARTJS} chartjs_text)
string(FIND "${chartjs_text}" ")chartjs\"" chartjs_delimiter)
if(NOT chartjs_delimiter EQUAL -1)
  message(FATAL_ERROR "${CHASSIS_CHARTJS} contains the raw-string delimiter of its embedding")
endif()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/chartjs_source.cpp.new
     "// Generated from ${CHASSIS_CHARTJS} by apps/chassis/CMakeLists.txt.\n"
     "#include \"report/chartjs_source.hpp\"\n"
     "namespace chassis::cli::report {\nconst char kChartJsSource[] = R\"chartjs(${chartjs_text})chartjs\";\n}\n")
configure_file(${CMAKE_CURRENT_BINARY_DIR}/chartjs_source.cpp.new ${CMAKE_CURRENT_BINARY_DIR}/chartjs_source.cpp
               COPYONLY)
set(chartjs_source ${CMAKE_CURRENT_BINARY_DIR}/chartjs_source.cpp)
# One literal of 200 kB: longer than the 64 kB ISO C++ asks compilers to support, which GCC and clang take.
set_source_files_properties(${chartjs_source} PROPERTIES COMPILE_OPTIONS "-Wno-overlength-strings"
                            SKIP_PRECOMPILE_HEADERS ON)

add_executable(chassis_cli main.cpp command_registry.cpp common.cpp write_output.cpp
               ${command_sources} ${report_sources} ${chartjs_source})
set_target_properties(chassis_cli PROPERTIES OUTPUT_NAME chassis)
target_include_directories(chassis_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(chassis_cli PRIVATE chassis::chassis CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(chassis_cli PRIVATE CHASSIS_VERSION="${PROJECT_VERSION}")
chassis_set_options(chassis_cli UNINSTRUMENTED)
# The CLI is glue over the library (options, JSON and text formatting); the numerics are in the library, built at
# the build type's optimisation. The glue's compile time is the header-only CLI11 and nlohmann-json templates
# instantiated in every command file: -Og and one precompiled header of those cut it about fourfold (GCC 12: 18.5 s
# at -O3 to under 5 s a command file), at no run-time cost anyone could notice.
target_compile_options(chassis_cli PRIVATE -Og)
target_precompile_headers(chassis_cli PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp> <memory> <optional> <string>
                          <vector>)
install(TARGETS chassis_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
