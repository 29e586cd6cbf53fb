find_package(Catch2 2 REQUIRED)
include(Catch)

# One Catch2 main, compiled once and shared by every test executable.
add_library(aug_catch_main OBJECT catch_main.cpp)
target_link_libraries(aug_catch_main PUBLIC Catch2::Catch2 aug_project_options)

# aug_add_catch_test(<name> <sources...> [LIBS <targets...>])
function(aug_add_catch_test name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS} $<TARGET_OBJECTS:aug_catch_main>)
  target_link_libraries(${name} PRIVATE aug::aug Catch2::Catch2 aug_project_options ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE AUG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  catch_discover_tests(${name} TEST_PREFIX "${name}: ")
endfunction()

foreach(layer model control estimation sim apps tools package embedded capi)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()

# Style is checked, not discussed: every C++ file must be as clang-format 14 writes it.
find_program(AUG_CLANG_FORMAT NAMES clang-format-14 clang-format)
if(AUG_CLANG_FORMAT)
  add_test(NAME format_check
           COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${AUG_CLANG_FORMAT}
                   -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/FormatCheck.cmake)
endif()
