# The built-in example design is embedded in the binary so that every command works
# without a file; examples/irec-3km.yaml is its single source.
file(READ ${PROJECT_SOURCE_DIR}/examples/irec-3km.yaml CALIBER_EXAMPLE_YAML)
configure_file(io/example_config.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/example_config.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${PROJECT_SOURCE_DIR}/examples/irec-3km.yaml)

add_library(caliber_core
  aero/aero_model.cpp
  aero/aero_tables.cpp
  aero/geometry.cpp
  core/numbers.cpp
  core/random.cpp
  core/units.cpp
  environment/atmosphere.cpp
  io/config.cpp
  io/config_schema.cpp
  io/csv.cpp
  io/schema_visitors.cpp
  io/datcom.cpp
  io/drag_file.cpp
  io/eng_file.cpp
  io/output_file.cpp
  io/yaml_reader.cpp
  mass/airframe_mass.cpp
  mass/component.cpp
  mass/mass_design.cpp
  mass/mass_model.cpp
  mass/motor_mass.cpp
  mass/shapes.cpp
  propulsion/motor.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/example_config.cpp)
target_include_directories(caliber_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(caliber_core PUBLIC Eigen3::Eigen PRIVATE yaml-cpp)
