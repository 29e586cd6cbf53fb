# SPDX-License-Identifier: MIT
# The C interface: a small static library over the header-only C++ controllers (float).
add_library(aug_c STATIC aug_c.cpp)
add_library(aug::c ALIAS aug_c)
target_include_directories(aug_c PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                        $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# aug (Eigen) is needed only to build the library: C users see aug_c.h alone. The warning target
# is build-only and never exported.
target_link_libraries(aug_c PRIVATE aug $<BUILD_INTERFACE:aug_project_options>)
if(NOT WIN32)
  target_link_libraries(aug_c PRIVATE m)  # sqrtf, tanf, ...: C consumers link libm through aug::c
endif()
# No exceptions or RTTI are needed by the wrappers; keep the archive MCU-friendly.
target_compile_options(aug_c PRIVATE -fno-exceptions -fno-rtti)
set_target_properties(aug_c PROPERTIES EXPORT_NAME c POSITION_INDEPENDENT_CODE ON)

install(FILES include/aug/aug_c.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/aug)
install(TARGETS aug_c EXPORT augTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
