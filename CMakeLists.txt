cmake_minimum_required(VERSION 3.25)
project(shadowbench VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SHADOWBENCH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SHADOWBENCH_WERROR "Treat warnings as errors" OFF)
option(SHADOWBENCH_FUZZ "Build only the libFuzzer targets (fuzz/) and the libraries they read through, with clang" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(SHADOWBENCH_WERROR)
  add_compile_options(-Werror)
endif()
if(SHADOWBENCH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(glm REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(OpenImageIO REQUIRED)
# Debian's OpenImageIO config lists /usr/include/opencv4 although libopencv-dev is not a dependency;
# CMake refuses a missing include path, and shadowbench does not use OpenCV.
get_target_property(_oiio_includes OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
list(FILTER _oiio_includes EXCLUDE REGEX "opencv")
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_oiio_includes}")
find_package(meshoptimizer REQUIRED)
find_package(OpenEXR REQUIRED)
# Where tests find the repository's suites and assets without depending on the working directory.
set(SHADOWBENCH_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# The fuzz tree is a build of its own (ci/fuzz, build-fuzz/): the libraries the fuzz targets read
# through, instrumented, and the targets; nothing of the renderer, the reference renderer or the tests.
if(SHADOWBENCH_FUZZ)
  include(fuzz/fuzz_tree.cmake)
  return()
endif()

find_package(TinyGLTF REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(Vulkan REQUIRED COMPONENTS glslc)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

enable_testing()
include(GoogleTest)

add_subdirectory(vocabulary)
add_subdirectory(scene)
add_subdirectory(image)
add_subdirectory(reference)
add_subdirectory(renderer)
add_subdirectory(harness)
add_subdirectory(reports)
add_subdirectory(store)
add_subdirectory(service)
add_subdirectory(cli)
add_subdirectory(suites)
add_subdirectory(tests)
add_subdirectory(fuzz)
