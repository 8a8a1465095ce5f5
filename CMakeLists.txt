# capsph: capillary SPH styles for LAMMPS, built as one plugin (capsph.so).
#   cmake -S . -B build -DLAMMPS_SOURCE_DIR=/path/to/lammps   (the tree or its src/)
#   cmake --build build
# The plugin must be compiled with the same MPI, integer sizes and exception
# setting as the LAMMPS it is loaded into.
cmake_minimum_required(VERSION 3.16)
project(capsph VERSION 0.1 LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "capsph: build out of source, e.g. cmake -S . -B build")
endif()

set(LAMMPS_SOURCE_DIR "" CACHE PATH "LAMMPS source tree (top level or its src/ folder)")
if(EXISTS "${LAMMPS_SOURCE_DIR}/src/version.h")
  set(LAMMPS_HEADER_DIR "${LAMMPS_SOURCE_DIR}/src")
elseif(EXISTS "${LAMMPS_SOURCE_DIR}/version.h")
  set(LAMMPS_HEADER_DIR "${LAMMPS_SOURCE_DIR}")
else()
  message(FATAL_ERROR "capsph: -DLAMMPS_SOURCE_DIR=<lammps tree> is required (no version.h under '${LAMMPS_SOURCE_DIR}')")
endif()
foreach(hdr lammpsplugin.h SPH/atom_vec_sph.h)
  if(NOT EXISTS "${LAMMPS_HEADER_DIR}/${hdr}")
    message(FATAL_ERROR "capsph: ${LAMMPS_HEADER_DIR} lacks ${hdr}; the LAMMPS tree needs the PLUGIN and SPH packages")
  endif()
endforeach()

# LAMMPS_VERSION_NUMBER (yyyymmdd) from version.h, for the API guards in capsph_api.h
file(STRINGS "${LAMMPS_HEADER_DIR}/version.h" _ver REGEX "^#define LAMMPS_VERSION ")
string(REGEX REPLACE ".*\"([0-9]+) ([A-Za-z]+) ([0-9]+)\".*" "\\1;\\2;\\3" _ver "${_ver}")
list(GET _ver 0 _day)
list(GET _ver 1 _mon)
list(GET _ver 2 _year)
set(_months Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
list(FIND _months ${_mon} _mi)
if(_mi LESS 0)
  message(FATAL_ERROR "capsph: cannot parse the LAMMPS version in ${LAMMPS_HEADER_DIR}/version.h")
endif()
math(EXPR _mi "${_mi} + 1")
math(EXPR LAMMPS_VERSION_NUMBER "${_year} * 10000 + ${_mi} * 100 + ${_day}")
message(STATUS "capsph: LAMMPS headers ${LAMMPS_HEADER_DIR}, version ${LAMMPS_VERSION_NUMBER}")

# the C++ standard the LAMMPS headers require (current releases C++17; 29 Sep 2021 C++11)
file(STRINGS "${LAMMPS_HEADER_DIR}/lmptype.h" _needs17 REGEX "requires a C\\+\\+17")
if(_needs17)
  set(CMAKE_CXX_STANDARD 17)
else()
  set(CMAKE_CXX_STANDARD 11)
endif()
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(LAMMPS_EXCEPTIONS "LAMMPS was built with -DLAMMPS_EXCEPTIONS=on" ON)
set(LAMMPS_SIZES "smallbig" CACHE STRING "LAMMPS integer sizes (smallbig, bigbig, smallsmall)")
option(BUILD_MPI "LAMMPS was built with MPI" ON)

file(GLOB CAPSPH_SOURCES CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/lammps_plugin/*.cpp")
add_library(capsph MODULE ${CAPSPH_SOURCES})
target_include_directories(capsph PRIVATE "${LAMMPS_HEADER_DIR}" "${LAMMPS_HEADER_DIR}/SPH"
                                          "${CMAKE_SOURCE_DIR}/lammps_plugin")
string(TOUPPER "${LAMMPS_SIZES}" _sizes)
target_compile_definitions(capsph PRIVATE LAMMPS_${_sizes} LAMMPS_VERSION_NUMBER=${LAMMPS_VERSION_NUMBER})
if(LAMMPS_EXCEPTIONS)
  target_compile_definitions(capsph PRIVATE LAMMPS_EXCEPTIONS)
endif()
if(BUILD_MPI)
  set(MPI_CXX_SKIP_MPICXX TRUE)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_link_libraries(capsph PRIVATE MPI::MPI_CXX)
else()
  target_include_directories(capsph PRIVATE "${LAMMPS_HEADER_DIR}/STUBS")
endif()
target_compile_options(capsph PRIVATE -Wall -Wextra -Wno-unused-parameter)
# the fused force loop vectorises its pair chunks with `omp simd` (no OpenMP runtime)
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-fopenmp-simd CAPSPH_HAVE_OMP_SIMD)
if(CAPSPH_HAVE_OMP_SIMD)
  target_compile_options(capsph PRIVATE -fopenmp-simd)
endif()
# no errno from sqrt (a branch that stops vectorisation); nothing in the plugin reads errno.
# No trapping floating-point arithmetic either: the pair functions' splines compute under a
# condition, and without AVX-512's masked lanes the compiler may if-convert them into a
# vector loop only when an operation on a lane that is not taken cannot trap (the values
# are the same; nothing in LAMMPS or the plugin enables floating-point traps)
target_compile_options(capsph PRIVATE -fno-math-errno -fno-trapping-math)
# the instruction set the plugin is compiled for (AVX2/AVX-512 gathers for the pair chunks):
# CAPSPH_ARCH = native (the default: this machine's CPU), an -march level such as x86-64-v3
# (AVX2 + FMA) or x86-64-v2 (SSE4.2), or "" for the compiler's default target (a plugin to be
# copied to any x86-64 machine; -DCAPSPH_NATIVE=OFF says the same, whatever CAPSPH_ARCH is);
# docs/speed-accuracy.md gives the time of each
option(CAPSPH_NATIVE "compile the plugin for this machine's CPU (-march=native)" ON)
set(CAPSPH_ARCH "native" CACHE STRING "-march= of the plugin (native, x86-64-v3, x86-64-v2; empty: the compiler's default)")
if(CAPSPH_NATIVE)
  set(_capsph_arch "${CAPSPH_ARCH}")
else()
  set(_capsph_arch "")
endif()
set(_capsph_target "generic")
if(_capsph_arch)
  check_cxx_compiler_flag(-march=${_capsph_arch} CAPSPH_HAVE_MARCH_${_capsph_arch})
  if(CAPSPH_HAVE_MARCH_${_capsph_arch})
    set(_capsph_target "${_capsph_arch}")
    target_compile_options(capsph PRIVATE -march=${_capsph_arch})
  elseif(_capsph_arch STREQUAL "native")
    message(WARNING "CAPSPH_ARCH=native: the compiler does not accept -march=native; the plugin is "
                    "built for the compiler's default target (slower pair loop: docs/speed-accuracy.md)")
  else()
    message(FATAL_ERROR "CAPSPH_ARCH=${_capsph_arch}: the compiler does not accept -march=${_capsph_arch}; "
                        "give another level (native, x86-64-v3, x86-64-v2) or -DCAPSPH_ARCH= for its default")
  endif()
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  # a portable plugin: its fast pair loop in three versions, chosen when it is loaded
  # (capsph_fluid_kernel.cpp), if the compiler and the loader can
  include(CheckCXXSourceCompiles)
  check_cxx_source_compiles("__attribute__((target_clones(\"arch=x86-64-v4\", \"arch=x86-64-v3\", \"default\")))
    int f(int x) { return x + 1; }
    int main() { return f(0) - 1; }" CAPSPH_HAVE_TARGET_CLONES)
  if(CAPSPH_HAVE_TARGET_CLONES)
    target_compile_definitions(capsph PRIVATE CAPSPH_DISPATCH)
  endif()
endif()
# the build target, for the bench's records (bench/run.py reads it from the plugin's directory)
file(WRITE "${CMAKE_BINARY_DIR}/capsph_target.txt" "${_capsph_target}\n")
set_target_properties(capsph PROPERTIES PREFIX "" SUFFIX ".so" LINK_FLAGS "-rdynamic")
