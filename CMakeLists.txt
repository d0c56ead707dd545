cmake_minimum_required(VERSION 3.25)
project(caliber VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CALIBER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CALIBER_BUILD_TESTS "Build the Catch2 test suite" ON)
option(CALIBER_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(CALIBER_MPI "Build caliber mc with MPI when found (split Monte Carlo runs across processes)" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(CALIBER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

option(CALIBER_FUZZ "Build only the libraries and the libFuzzer targets of fuzz/ (clang; scripts/fuzz.sh)" OFF)
if(CALIBER_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  find_package(yaml-cpp REQUIRED)
  find_package(OpenMP REQUIRED)
  find_package(pugixml REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
  find_package(ZLIB REQUIRED)
  add_subdirectory(lib)
  add_subdirectory(sim)
  add_subdirectory(fuzz)
  return()
endif()

# Every dependency comes from Debian's packages (see scripts/setup-debian.sh).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(NLopt REQUIRED)
find_package(OpenMP REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(pugixml REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
# libzip through pkg-config: Debian 12's libzip CMake package names tools it does not ship.
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
# zlib for the gzip-compressed XML of early OpenRocket files (libzip-dev depends on zlib1g-dev).
find_package(ZLIB REQUIRED)

# Folders depend one way: lib <- sim <- optimize <- studies <- app.
add_subdirectory(lib)
add_subdirectory(sim)
add_subdirectory(optimize)
add_subdirectory(studies)
add_subdirectory(app)

if(CALIBER_BUILD_TESTS)
  find_package(Catch2 REQUIRED)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(fuzz)  # the fuzz targets' replays of their corpus and reproducers
endif()

if(CALIBER_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
