# SPDX-License-Identifier: MIT
# The C interface (capi/): only when the library is built (AUG_BUILD_C_API).
if(NOT TARGET aug_c)
  return()
endif()
enable_language(C)

# The same state sequences through the C++ controllers and the C API: bit-identical outputs.
aug_add_catch_test(aug_tests_capi test_capi.cpp SANITIZE LIBS aug_c)

# A C99 program (compiled as C, warnings are errors) that uses only aug_c.h.
add_executable(aug_capi_c_program test_capi_program.c)
set_target_properties(aug_capi_c_program PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                                                    C_EXTENSIONS OFF)
target_compile_options(aug_capi_c_program PRIVATE -Wall -Wextra -Wpedantic -Wstrict-prototypes
                                                  -Werror)
target_link_libraries(aug_capi_c_program PRIVATE aug_c aug_project_options m)
add_test(NAME capi_c_program COMMAND aug_capi_c_program)
set_tests_properties(capi_c_program PROPERTIES LABELS sanitize)
set_property(GLOBAL APPEND PROPERTY aug_sanitizer_targets aug_capi_c_program)
