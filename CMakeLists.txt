cmake_minimum_required(VERSION 3.25)
project(hsfanim VERSION 0.1.0 LANGUAGES CXX)

set(HSFANIM_MASTER_PROJECT OFF)
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(HSFANIM_MASTER_PROJECT ON)
endif()

option(HSFANIM_BUILD_TESTS "Build the tests" ${HSFANIM_MASTER_PROJECT})
option(HSFANIM_INSTALL "Generate the install target" ${HSFANIM_MASTER_PROJECT})
option(HSFANIM_WERROR "Treat warnings as errors" OFF)
option(HSFANIM_FUZZ_WITH_LIBFUZZER "Link the fuzz targets with libFuzzer (clang) instead of the replay main" OFF)
option(HSFANIM_FUZZ_WITH_AFL "Link the fuzz targets with AFL++'s libFuzzer driver (CMAKE_CXX_COMPILER afl-clang-fast++) instead of the replay main" OFF)
set(HSFANIM_FUZZ_LIBXML2_PREFIX "" CACHE PATH
    "Link the fuzz targets against the libxml2 installed here (tests/fuzz/libxml2/build-instrumented.sh) instead of the system one")
option(HSFANIM_BUILD_BENCHMARKS "With the tests, build the Google Benchmark programs of tests/bench (skipped when libbenchmark is missing)" ON)
set(HSFANIM_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

if(HSFANIM_SANITIZE)
  add_compile_options(-fsanitize=${HSFANIM_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${HSFANIM_SANITIZE})
endif()

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
if(HSFANIM_FUZZ_LIBXML2_PREFIX)
  # The instrumented libxml2 comes first (a fresh build directory: pkg-config's result is cached).
  set(ENV{PKG_CONFIG_PATH} "${HSFANIM_FUZZ_LIBXML2_PREFIX}/lib/pkgconfig:$ENV{PKG_CONFIG_PATH}")
endif()
pkg_check_modules(LIBXML2 REQUIRED IMPORTED_TARGET libxml-2.0)
if(HSFANIM_FUZZ_LIBXML2_PREFIX AND NOT LIBXML2_LIBDIR STREQUAL "${HSFANIM_FUZZ_LIBXML2_PREFIX}/lib")
  message(FATAL_ERROR "HSFANIM_FUZZ_LIBXML2_PREFIX: no libxml-2.0.pc under ${HSFANIM_FUZZ_LIBXML2_PREFIX}/lib/pkgconfig "
                      "(found ${LIBXML2_LIBDIR}); run tests/fuzz/libxml2/build-instrumented.sh first")
endif()
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

# Warnings are per target; strictness comes from HSFANIM_WERROR.
function(hsfanim_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wshadow -Wconversion -Wsign-conversion
                                           -Wnon-virtual-dtor -Wold-style-cast)
  # GCC 12 reports -Wrestrict inside libstdc++'s operator+(const char*, string&&)
  # at -O2 and above, a false positive fixed in GCC 13 (GCC bug 105651).
  target_compile_options(${target} PRIVATE
    $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)
  if(HSFANIM_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

add_subdirectory(schema)
add_subdirectory(validator)
add_subdirectory(compiler)
add_subdirectory(runtime-min)
add_subdirectory(man)
if(HSFANIM_INSTALL)
  include(cmake/package.cmake)
endif()

if(HSFANIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
