cmake_minimum_required(VERSION 3.25)
project(cg_workbench VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(CGW_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer (float-cast-overflow included)" OFF)
option(CGW_FUZZ "Build only the libFuzzer targets of fuzz/ (needs clang: preset fuzz)" OFF)
option(CGW_WERROR "Treat warnings as errors" ON)
# OFF: no per-instruction-set copies of the lane loops (common/vector_clones.h): each is compiled
# once, for the x86-64 baseline, and the eight-lane AVX-512 paths are left out. The sanitizer
# build (preset asan) is built so, which keeps that configuration a tested product.
option(CGW_VECTOR_CLONES "Compile the lane loops for AVX2 and AVX-512 beside the baseline" ON)
option(CGW_BENCHMARKS "Build the Google Benchmark programs (benchmarks/)" ON)
# Only for measuring what trace sites cost when no trace is asked for (scripts/measure_trace_cost.sh).
option(CGW_COMPILE_OUT_TRACES "Compile every algorithm's trace recording out" OFF)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
# g++ 12 at -O3 reports std::string concatenations as overlapping memcpy (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-restrict)
endif()
# No fused multiply-add anywhere: GCC contracts a * b + c by default even under -std=c++20, so a build
# for a CPU with FMA (-march=native, or a clone for x86-64-v3/v4: common/vector_clones.h) would round
# the vector paths differently from the scalar code they must match bit for bit. (An x86-64-v4
# clone without this flag had 180 FMAs in sample_mip_run alone.)
add_compile_options(-ffp-contract=off)
if(CGW_WERROR)
  add_compile_options(-Werror)
endif()
if(NOT CGW_VECTOR_CLONES)
  add_compile_definitions(CGW_NO_VECTOR_CLONES)
endif()
if(CGW_COMPILE_OUT_TRACES)
  add_compile_definitions(CGW_NO_TRACES)
endif()
if(CGW_SANITIZE)
  # float-cast-overflow is not part of "undefined": a double too large for the int it is cast to.
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined,float-cast-overflow)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()

# --- Dependencies: Debian 12 packages only, nothing vendored or downloaded. ---
find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(glfw3 REQUIRED)
# Debian 12's OpenImageIOConfig.cmake names /usr/include/opencv4, which is not installed;
# its pkg-config file works.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

if(CGW_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

add_subdirectory(core)
add_subdirectory(workbench)
if(CGW_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

enable_testing()
add_subdirectory(tests)
