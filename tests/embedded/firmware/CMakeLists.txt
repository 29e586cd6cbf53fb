# Bare-metal Cortex-M4F image around the float controllers. Configured only with the toolchain
# file, by tests/embedded/check_firmware.cmake (ctest: embedded_firmware):
#   cmake -S tests/embedded/firmware -B <dir> -DCMAKE_TOOLCHAIN_FILE=cmake/arm-none-eabi.cmake
cmake_minimum_required(VERSION 3.16)
project(aug_firmware LANGUAGES C CXX)

if(NOT CMAKE_CROSSCOMPILING)
  message(FATAL_ERROR "aug_firmware: configure with -DCMAKE_TOOLCHAIN_FILE=<aug>/cmake/arm-none-eabi.cmake")
endif()

get_filename_component(_aug_root ${CMAKE_CURRENT_SOURCE_DIR}/../../.. ABSOLUTE)
set(AUG_SOURCE_DIR ${_aug_root} CACHE PATH "aug source tree (include/ is used)")
# Header-only Eigen from the host: searched for nowhere (the find root is the target's).
set(AUG_EIGEN_INCLUDE_DIR /usr/include/eigen3 CACHE PATH "Eigen 3 headers")
if(NOT EXISTS ${AUG_EIGEN_INCLUDE_DIR}/Eigen/Core)
  message(FATAL_ERROR "aug_firmware: no Eigen/Core under AUG_EIGEN_INCLUDE_DIR=${AUG_EIGEN_INCLUDE_DIR}")
endif()

set(CMAKE_C_STANDARD 11)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

set(linker_script ${CMAKE_CURRENT_SOURCE_DIR}/cortex_m4.ld)
add_executable(aug_firmware firmware.cpp startup.c)
set_target_properties(aug_firmware PROPERTIES SUFFIX ".elf" LINK_DEPENDS ${linker_script})
target_include_directories(aug_firmware PRIVATE ${AUG_SOURCE_DIR}/include)
target_include_directories(aug_firmware SYSTEM PRIVATE ${AUG_EIGEN_INCLUDE_DIR})
target_compile_definitions(aug_firmware PRIVATE
  NDEBUG EIGEN_NO_DEBUG          # no assert(): it would pull in printf and friends
  EIGEN_DONT_VECTORIZE           # no SIMD on a Cortex-M4
  EIGEN_MAX_STATIC_ALIGN_BYTES=0 # fixed-size objects need no over-alignment
  EIGEN_NO_MALLOC)               # Eigen heap use asserts (debug builds); the test checks nm
target_compile_options(aug_firmware PRIVATE
  -Wall -Wextra -Wpedantic -Wshadow -Werror -Wdouble-promotion
  -fstack-usage -fcallgraph-info=su  # per-function frames and the call graph, for the test
  -fno-math-errno                    # sqrtf becomes vsqrt.f32; libm never needs errno
  $<$<COMPILE_LANGUAGE:CXX>:-fno-threadsafe-statics -fno-use-cxa-atexit>)
target_link_options(aug_firmware PRIVATE
  -nostartfiles --specs=nano.specs --specs=nosys.specs -T${linker_script}
  -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/aug_firmware.map -Wl,--print-memory-usage)
target_link_libraries(aug_firmware PRIVATE m)
