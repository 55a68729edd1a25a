find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(chassis_cli main.cpp command_registry.cpp common.cpp output.cpp html_report.cpp report.cpp ${command_sources})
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
