add_library(caliber_optimize design_problem.cpp solvers.cpp derive.cpp diagnosis.cpp verdict.cpp)
target_link_libraries(caliber_optimize PUBLIC caliber_sim PRIVATE NLopt::nlopt PkgConfig::IPOPT)
