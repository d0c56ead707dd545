add_executable(caliber_bench
  main.cpp
  bench_aero.cpp
  bench_catalog.cpp
  bench_descent.cpp
  bench_environment.cpp
  bench_flight2d.cpp
  bench_flight6d.cpp
  bench_landing.cpp
  bench_monte_carlo.cpp
  bench_optimize.cpp)
target_link_libraries(caliber_bench PRIVATE caliber_optimize caliber_studies benchmark::benchmark)
target_compile_definitions(caliber_bench PRIVATE CALIBER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
