include(Catch)

add_executable(caliber_tests
  main.cpp
  test_aero.cpp
  test_aero_tables_file.cpp
  test_aero_envelope.cpp
  test_ascent_margin.cpp
  test_atmosphere.cpp
  test_catalog.cpp
  test_catalog_study.cpp
  test_config.cpp
  test_datcom.cpp
  test_descent.cpp
  test_environment.cpp
  test_environment_flight.cpp
  test_display_units.cpp
  test_drag_file.cpp
  test_flight2d.cpp
  test_flight6d.cpp
  test_hardening.cpp
  test_integrators.cpp
  test_kml.cpp
  test_landing.cpp
  test_mass.cpp
  test_mc_landing.cpp
  test_monte_carlo.cpp
  test_motor.cpp
  test_motor_files.cpp
  test_optimize.cpp
  test_ork.cpp
  test_ork_import.cpp
  test_outputs.cpp
  test_progress.cpp
  test_real_flights.cpp
  test_report.cpp
  test_report_html.cpp
  test_report_plots.cpp
  test_rocket_config.cpp
  test_requirements.cpp
  test_robust_design.cpp
  test_schema.cpp
  test_streaming_statistics.cpp
  test_turbulence.cpp
  test_units.cpp
  test_weather_config.cpp)
target_link_libraries(caliber_tests PRIVATE caliber_studies Catch2::Catch2 pugixml::pugixml
  nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)
# Test data live in the repository: examples/motors holds real RASP curves (ThrustCurve.org
# data as shipped in OpenRocket's database) and one malformed file.
target_compile_definitions(caliber_tests PRIVATE CALIBER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(caliber_tests)

# End-to-end tests of the command line: exit codes, help, errors, outputs.
add_test(NAME cli COMMAND ${CMAKE_COMMAND}
  -DCALIBER=$<TARGET_FILE:caliber> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
  -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.cmake)

# GCC 12 with -O2 and the sanitizers reports -Wmaybe-uninitialized inside libstdc++'s
# std::function as instantiated by std::regex (a false positive of the optimiser, not in our
# code); it is silenced for the files that use std::regex only: Catch2's main and two tests.
set_source_files_properties(main.cpp test_catalog.cpp test_report_html.cpp
  PROPERTIES COMPILE_OPTIONS "-Wno-maybe-uninitialized")

# lib/'s physics stays free of the configuration (issue: one schema, lib/ by domain).
add_test(NAME architecture COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/architecture_test.cmake)
