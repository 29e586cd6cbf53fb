# SPDX-License-Identifier: MIT
# CMake toolchain file: bare-metal Cortex-M4F (single-precision FPU, hard-float ABI) with the
# Debian arm-none-eabi toolchain (gcc-arm-none-eabi, libnewlib-arm-none-eabi,
# libstdc++-arm-none-eabi-newlib, binutils-arm-none-eabi).
#
#   cmake -S <project> -B <build> -DCMAKE_TOOLCHAIN_FILE=<aug>/cmake/arm-none-eabi.cmake
#
# No startup code, linker script or C library selection here: that belongs to the firmware
# (tests/embedded/firmware shows one: -nostartfiles, its own vector table and linker script,
# newlib-nano with the nosys stubs). Eigen is header-only and is NOT searched for under the
# target root: pass the host's headers explicitly, e.g.
#   target_include_directories(fw SYSTEM PRIVATE /usr/include/eigen3)
# (never /usr/include itself: that is the host's C library).

set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(AUG_ARM_TRIPLE arm-none-eabi)
set(CMAKE_C_COMPILER ${AUG_ARM_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${AUG_ARM_TRIPLE}-g++)
set(CMAKE_ASM_COMPILER ${AUG_ARM_TRIPLE}-gcc)
find_program(CMAKE_OBJCOPY ${AUG_ARM_TRIPLE}-objcopy)
find_program(CMAKE_SIZE ${AUG_ARM_TRIPLE}-size)
find_program(CMAKE_NM ${AUG_ARM_TRIPLE}-nm)

# The compiler checks cannot link without a linker script and startup code.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(AUG_ARM_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
set(AUG_ARM_COMMON_FLAGS "${AUG_ARM_CPU_FLAGS} -O2 -ffunction-sections -fdata-sections")
set(CMAKE_C_FLAGS_INIT "${AUG_ARM_COMMON_FLAGS}")
set(CMAKE_CXX_FLAGS_INIT "${AUG_ARM_COMMON_FLAGS} -fno-exceptions -fno-rtti")
set(CMAKE_ASM_FLAGS_INIT "${AUG_ARM_CPU_FLAGS}")
# Keep -O2 in Release too (CMake would append -O3 to any *_FLAGS_RELEASE_INIT); cache entries set
# here are not overwritten by CMake's compiler defaults.
foreach(lang C CXX)
  set(CMAKE_${lang}_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "Release flags (arm-none-eabi)")
  set(CMAKE_${lang}_FLAGS_RELWITHDEBINFO "-O2 -g -DNDEBUG" CACHE STRING "(arm-none-eabi)")
endforeach()
set(CMAKE_EXE_LINKER_FLAGS_INIT "${AUG_ARM_CPU_FLAGS} -Wl,--gc-sections")

# Libraries, headers and packages only from the target's root, never the host's.
set(CMAKE_FIND_ROOT_PATH /usr/lib/${AUG_ARM_TRIPLE})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
