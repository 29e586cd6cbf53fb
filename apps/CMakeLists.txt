# SPDX-License-Identifier: MIT
find_package(CLI11 CONFIG REQUIRED)

add_executable(aug_trim aug_trim.cpp)
target_link_libraries(aug_trim PRIVATE aug::aug CLI11::CLI11 aug_project_options)
add_executable(aug_linearize aug_linearize.cpp)
target_link_libraries(aug_linearize PRIVATE aug::aug CLI11::CLI11 aug_project_options)
install(TARGETS aug_trim aug_linearize RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(AUG_WITH_SUNDIALS)
  find_package(tomlplusplus REQUIRED)
  find_package(Threads REQUIRED)
  # The scenario reader compiled once (scenario_file.hpp says why).
  add_library(aug_scenario_reader STATIC scenario_file.cpp)
  target_include_directories(aug_scenario_reader PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(aug_scenario_reader PUBLIC aug::aug tomlplusplus::tomlplusplus
                                            PRIVATE aug_project_options)
  # The simulation compiled once for the apps and the scenario tests (run_scenario.hpp says why);
  # whatever flies scenarios also reads them, so it brings the reader.
  add_library(aug_scenario_run STATIC run_scenario.cpp)
  target_include_directories(aug_scenario_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(aug_scenario_run PUBLIC aug::aug aug::cvode aug_scenario_reader
                                         PRIVATE aug_project_options)
  add_executable(aug_sim aug_sim.cpp)
  target_link_libraries(aug_sim PRIVATE aug_scenario_run CLI11::CLI11 tomlplusplus::tomlplusplus
                                        Threads::Threads aug_project_options)
  target_compile_definitions(
    aug_sim PRIVATE AUG_SOURCE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/data/scenarios"
                    AUG_INSTALL_SCENARIO_DIR="${CMAKE_INSTALL_FULL_DATADIR}/aug/scenarios")
  add_executable(aug_mc aug_mc.cpp)
  target_link_libraries(aug_mc PRIVATE aug_scenario_run CLI11::CLI11 tomlplusplus::tomlplusplus
                                       Threads::Threads aug_project_options)
  target_compile_definitions(
    aug_mc PRIVATE AUG_SOURCE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/data/scenarios"
                   AUG_INSTALL_SCENARIO_DIR="${CMAKE_INSTALL_FULL_DATADIR}/aug/scenarios")
  install(TARGETS aug_sim aug_mc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  # aug_tune needs NLopt's C++ API (Debian libnlopt-cxx-dev, scripts/install-deps.sh).
  # nlopt.hpp is a header over the C library: either of Debian's two config packages will do.
  find_package(NLopt CONFIG QUIET)
  if(TARGET NLopt::nlopt_cxx OR TARGET NLopt::nlopt)
    add_executable(aug_tune aug_tune.cpp)
    target_link_libraries(aug_tune PRIVATE aug_scenario_run CLI11::CLI11
                                           tomlplusplus::tomlplusplus
                                           $<IF:$<TARGET_EXISTS:NLopt::nlopt_cxx>,NLopt::nlopt_cxx,NLopt::nlopt>
                                           Threads::Threads aug_project_options)
    install(TARGETS aug_tune RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  else()
    message(STATUS "aug_tune not built: NLopt C++ (libnlopt-cxx-dev) not found")
  endif()
endif()

# The field calibration (docs/field-validation.md): Eigen's unsupported Levenberg-Marquardt.
add_executable(aug_calibrate aug_calibrate.cpp)
target_link_libraries(aug_calibrate PRIVATE aug::aug CLI11::CLI11 aug_project_options)
if(AUG_WITH_SUNDIALS)
  target_link_libraries(aug_calibrate PRIVATE aug::cvode)
  target_compile_definitions(aug_calibrate PRIVATE AUG_CALIBRATE_WITH_CVODE=1)
endif()
install(TARGETS aug_calibrate RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
