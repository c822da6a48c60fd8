cmake_minimum_required(VERSION 3.25)
project(icpgolog VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ICP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ICP_FUZZ "Build the libFuzzer harnesses (needs clang)" OFF)

add_compile_options(-Wall -Wextra -Werror)
add_compile_definitions(ICP_VERSION="${PROJECT_VERSION}")
if(ICP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# The libFuzzer harnesses (tests/*/test_fuzz_*.sh build them without CMake
# too): every one with the fuzzer and the address and undefined-behaviour
# sanitizers, which only clang has.
set(ICP_FUZZ_TARGETS OFF)
if(ICP_FUZZ)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    set(ICP_FUZZ_TARGETS ON)
  else()
    message(WARNING "ICP_FUZZ needs clang (CMAKE_CXX_COMPILER=clang++); fuzz targets skipped")
  endif()
endif()
function(icp_add_fuzz_target name)
  add_executable(${name} ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(box2d REQUIRED)
find_package(GTest REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
find_package(benchmark QUIET)

enable_testing()
include(GoogleTest)

add_subdirectory(protocol)
add_subdirectory(sim)
add_subdirectory(agent_cpp)
