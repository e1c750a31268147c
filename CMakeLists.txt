cmake_minimum_required(VERSION 3.25)
project(needlesteer
    VERSION 0.1.0
    DESCRIPTION "Operator console and control for robot-assisted duty-cycled needle steering"
    HOMEPAGE_URL "https://example.invalid/needlesteer"
    LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(NEEDLESTEER_BUILD_TESTS "Build the test suite" ON)
option(NEEDLESTEER_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(NEEDLESTEER_BUILD_FUZZ "libFuzzer targets (clang only)" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(Dependencies)
include(ProjectWarnings)

configure_file(core/common/version.h.in "${CMAKE_CURRENT_BINARY_DIR}/generated/core/common/version.h" @ONLY)

# Dependencies point one way: app -> widgets -> core, app -> sim -> hw -> core.
add_subdirectory(core)
add_subdirectory(hw)
add_subdirectory(sim)
add_subdirectory(widgets)
add_subdirectory(resources)
add_subdirectory(app)

if(NEEDLESTEER_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
if(NEEDLESTEER_BUILD_BENCH)
    add_subdirectory(bench)
endif()
if(NEEDLESTEER_BUILD_FUZZ)
    add_subdirectory(fuzz)
endif()
add_subdirectory(packaging)
