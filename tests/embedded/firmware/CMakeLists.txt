# SPDX-License-Identifier: MIT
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

# Flags of every image.
function(aug_firmware_image target linker_script)
  add_executable(${target} ${ARGN})
  set_target_properties(${target} PROPERTIES SUFFIX ".elf" LINK_DEPENDS
                        "${linker_script};${CMAKE_CURRENT_SOURCE_DIR}/sections.ld")
  target_include_directories(${target} PRIVATE ${AUG_SOURCE_DIR}/include)
  target_include_directories(${target} SYSTEM PRIVATE ${AUG_EIGEN_INCLUDE_DIR})
  target_compile_definitions(${target} PRIVATE
    NDEBUG EIGEN_NO_DEBUG          # no assert(): it would pull in printf and friends
    EIGEN_DONT_VECTORIZE           # no SIMD on a Cortex-M4
    EIGEN_MAX_STATIC_ALIGN_BYTES=0 # fixed-size objects need no over-alignment
    EIGEN_NO_MALLOC)               # Eigen heap use asserts (debug builds); the test checks nm
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Werror -Wdouble-promotion
    -fno-math-errno                    # sqrtf becomes vsqrt.f32; libm never needs errno
    $<$<COMPILE_LANGUAGE:CXX>:-fno-threadsafe-statics -fno-use-cxa-atexit>)
  target_link_options(${target} PRIVATE
    -nostartfiles --specs=nano.specs --specs=nosys.specs -L${CMAKE_CURRENT_SOURCE_DIR}
    -T${linker_script} -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/${target}.map -Wl,--print-memory-usage)
  target_link_libraries(${target} PRIVATE m)
endfunction()

# The size and stack image (check_firmware.cmake): per-function frames and the call graph.
aug_firmware_image(aug_firmware ${CMAKE_CURRENT_SOURCE_DIR}/cortex_m4.ld firmware.cpp startup.c)
target_compile_options(aug_firmware PRIVATE -fstack-usage -fcallgraph-info=su)

# Flash per structure: the same image with one structure (or none: the baseline of start-up
# code and C library) compiled in; check_firmware.cmake subtracts the sizes.
foreach(variant none single_loop cascade)
  aug_firmware_image(aug_firmware_only_${variant} ${CMAKE_CURRENT_SOURCE_DIR}/cortex_m4.ld
                     firmware.cpp startup.c)
  target_compile_definitions(aug_firmware_only_${variant} PRIVATE AUG_FW_ONLY_${variant})
endforeach()

# The emulated closed loop (run_qemu.py, QEMU mps2-an386): a float plant flown by both
# structures, output through semihosting. -ffp-contract=off here and in the host build of the
# same source (tests/embedded/CMakeLists.txt): no fused multiply-add on one side only.
aug_firmware_image(aug_closed_loop ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld closed_loop.cpp
                   semihosting.c startup.c)
target_compile_definitions(aug_closed_loop PRIVATE AUG_FW_SEMIHOSTING)
target_compile_options(aug_closed_loop PRIVATE -ffp-contract=off)
