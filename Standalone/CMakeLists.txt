# The `arco` command line: renderer, research commands, benchmarks.
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
find_package(CLI11 CONFIG REQUIRED)
find_package(PNG REQUIRED)
pkg_check_modules(RTAUDIO REQUIRED IMPORTED_TARGET rtaudio)  # arco play: audio out
pkg_check_modules(RTMIDI REQUIRED IMPORTED_TARGET rtmidi)    # arco play --midi-in
pkg_check_modules(EBUR128 REQUIRED IMPORTED_TARGET libebur128)  # arco render --loudness: EBU R128

file(GLOB_RECURSE ARCO_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER ARCO_CLI_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(arco_cli STATIC ${ARCO_CLI_SOURCES})
target_include_directories(arco_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(arco_cli PUBLIC arco_experiments PkgConfig::SNDFILE CLI11::CLI11 nlohmann_json::nlohmann_json PNG::PNG
                      PkgConfig::RTAUDIO PkgConfig::RTMIDI PkgConfig::EBUR128)

add_executable(arco main.cpp)
target_link_libraries(arco PRIVATE arco_cli Threads::Threads)
