add_library(caliber_studies aero_study.cpp design_report.cpp design_study.cpp html_report.cpp
            landing_output.cpp mc_study.cpp output.cpp plot.cpp response.cpp sim_study.cpp
            sweep.cpp)
target_link_libraries(caliber_studies PUBLIC caliber_optimize PRIVATE nlohmann_json::nlohmann_json)
