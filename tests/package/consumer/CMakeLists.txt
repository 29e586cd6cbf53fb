# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.16)
project(aug_consumer LANGUAGES CXX)
find_package(aug CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE aug::aug)
if(TARGET aug::c)  # the optional C interface, when the package was built with it
  target_link_libraries(consumer PRIVATE aug::c)
  target_compile_definitions(consumer PRIVATE AUG_CONSUMER_WITH_C_API)
endif()
