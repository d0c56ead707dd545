add_library(caliber_sim ascent_margin.cpp descent.cpp flight2d.cpp flight6d.cpp landing.cpp monte_carlo.cpp statistics.cpp)
target_link_libraries(caliber_sim PUBLIC caliber_config)
# OpenMP only where Monte Carlo runs; no header of sim/ includes omp.h.
set_source_files_properties(monte_carlo.cpp PROPERTIES COMPILE_OPTIONS "${OpenMP_CXX_FLAGS}")
target_link_libraries(caliber_sim PRIVATE OpenMP::OpenMP_CXX)
