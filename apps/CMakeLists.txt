find_package(CLI11 CONFIG REQUIRED)

add_executable(aug_trim aug_trim.cpp)
target_link_libraries(aug_trim PRIVATE aug::aug CLI11::CLI11 aug_project_options)
install(TARGETS aug_trim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
