# SPDX-License-Identifier: MIT
# embedded_firmware: the float controllers in a bare-metal Cortex-M4F image (firmware/), built
# with cmake/arm-none-eabi.cmake in a sub-build; fails on any heap or exception machinery in the
# image and prints its size and stack use (check_firmware.cmake).
find_program(AUG_ARM_CXX arm-none-eabi-g++)
find_program(AUG_ARM_NM arm-none-eabi-nm)
find_program(AUG_ARM_SIZE arm-none-eabi-size)
find_program(AUG_ARM_OBJDUMP arm-none-eabi-objdump)
find_program(AUG_ARM_CXXFILT arm-none-eabi-c++filt)
if(NOT AUG_ARM_CXX OR NOT AUG_ARM_NM OR NOT AUG_ARM_SIZE OR NOT AUG_ARM_OBJDUMP)
  message(STATUS "embedded_firmware test skipped: arm-none-eabi-g++/nm/size/objdump not found "
                 "(bash scripts/install-deps.sh --embedded)")
  return()
endif()

# Header-only Eigen: the host's headers, handed to the cross build explicitly.
get_target_property(aug_eigen_include Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
list(GET aug_eigen_include 0 aug_eigen_include)

add_test(NAME embedded_firmware
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DBINARY_DIR=${CMAKE_CURRENT_BINARY_DIR} -DEIGEN_INCLUDE_DIR=${aug_eigen_include}
                 -DARM_CXX=${AUG_ARM_CXX} -DARM_NM=${AUG_ARM_NM} -DARM_SIZE=${AUG_ARM_SIZE}
                 -DARM_OBJDUMP=${AUG_ARM_OBJDUMP} -DARM_CXXFILT=${AUG_ARM_CXXFILT}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_firmware.cmake)
set_tests_properties(embedded_firmware PROPERTIES LABELS embedded TIMEOUT 900 PROCESSORS 2
                                                   FIXTURES_SETUP embedded_images)

# embedded_qemu: the closed-loop image of the same sub-build (firmware/closed_loop.cpp) run under
# QEMU (mps2-an386, Cortex-M4F) and compared with this host build of the same source
# (run_qemu.py states the tolerance); skipped (exit 77) without qemu-system-arm.
add_executable(embedded_closed_loop_host firmware/closed_loop.cpp firmware/closed_loop_host.cpp)
target_link_libraries(embedded_closed_loop_host PRIVATE aug::aug aug_project_options)
# The target's floating-point semantics: no contraction into FMA, no SIMD reordering in Eigen.
target_compile_definitions(embedded_closed_loop_host PRIVATE EIGEN_DONT_VECTORIZE)
target_compile_options(embedded_closed_loop_host PRIVATE -ffp-contract=off)
find_program(AUG_QEMU_ARM qemu-system-arm)
if(NOT AUG_QEMU_ARM)
  set(AUG_QEMU_ARM qemu-system-arm)  # run_qemu.py reports the skip
endif()
aug_add_python_test(embedded_qemu ${CMAKE_CURRENT_SOURCE_DIR}/run_qemu.py
                    ${CMAKE_CURRENT_BINARY_DIR}/firmware/aug_closed_loop.elf
                    $<TARGET_FILE:embedded_closed_loop_host> --qemu ${AUG_QEMU_ARM} --timeout 300)
set_tests_properties(embedded_qemu PROPERTIES LABELS embedded TIMEOUT 400 SKIP_RETURN_CODE 77
                                              FIXTURES_REQUIRED embedded_images)
