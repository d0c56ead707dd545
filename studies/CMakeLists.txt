add_library(caliber_studies aero_study.cpp catalog_study.cpp design_report.cpp design_study.cpp
            html_report.cpp landing_output.cpp mc_study.cpp output.cpp plot.cpp report_plots.cpp
            response.cpp sim_study.cpp sweep.cpp)
target_link_libraries(caliber_studies PUBLIC caliber_optimize PRIVATE nlohmann_json::nlohmann_json
                      OpenMP::OpenMP_CXX)
# The catalog search optimizes its motors in parallel; no header of studies/ includes omp.h.
set_source_files_properties(catalog_study.cpp PROPERTIES COMPILE_OPTIONS "${OpenMP_CXX_FLAGS}")
