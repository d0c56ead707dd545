add_library(caliber_optimize design_problem.cpp solvers.cpp derive.cpp diagnosis.cpp verdict.cpp
            robust.cpp)
target_link_libraries(caliber_optimize PUBLIC caliber_sim PRIVATE NLopt::nlopt PkgConfig::IPOPT
                      OpenMP::OpenMP_CXX)
# The max-probability estimator sums its samples in parallel; no header of optimize/ includes
# omp.h.
set_source_files_properties(robust.cpp PROPERTIES COMPILE_OPTIONS "${OpenMP_CXX_FLAGS}")
