# lib/ by domain, one target each. The physics targets (core, environment, propulsion, mass,
# aero) link neither yaml-cpp nor the configuration: a model takes its own parameter struct.
# caliber_formats reads the files users have (no YAML); caliber_config is the one boundary
# where the design file becomes those parameter structs.

add_library(caliber_core core/numbers.cpp core/progress.cpp core/random.cpp core/text_lines.cpp
            core/units.cpp)
target_include_directories(caliber_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(caliber_core PUBLIC Eigen3::Eigen)

add_library(caliber_environment environment/atmosphere.cpp environment/turbulence.cpp
            environment/wind.cpp)
target_link_libraries(caliber_environment PUBLIC caliber_core)

add_library(caliber_propulsion propulsion/motor.cpp)
target_link_libraries(caliber_propulsion PUBLIC caliber_core)

add_library(caliber_mass
  mass/airframe_mass.cpp
  mass/component.cpp
  mass/mass_design.cpp
  mass/mass_model.cpp
  mass/motor_mass.cpp
  mass/shapes.cpp)
target_link_libraries(caliber_mass PUBLIC caliber_core)

add_library(caliber_aero aero/aero_model.cpp aero/aero_tables.cpp aero/geometry.cpp)
target_link_libraries(caliber_aero PUBLIC caliber_core caliber_environment caliber_mass)

add_library(caliber_formats
  io/atmosphere_file.cpp
  io/csv.cpp
  io/drag_file.cpp
  io/eng_file.cpp
  io/kml.cpp
  io/motor_catalog.cpp
  io/motor_file.cpp
  io/ork_file.cpp
  io/output_file.cpp
  io/rse_file.cpp
  io/thrust_csv.cpp)
target_link_libraries(caliber_formats PUBLIC caliber_environment caliber_propulsion caliber_aero
  PRIVATE pugixml::pugixml PkgConfig::LIBZIP ZLIB::ZLIB)

# The built-in example design is embedded in the binary so that every command works
# without a file; examples/irec-3km.yaml is its single source.
file(READ ${PROJECT_SOURCE_DIR}/examples/irec-3km.yaml CALIBER_EXAMPLE_YAML)
configure_file(io/example_config.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/example_config.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${PROJECT_SOURCE_DIR}/examples/irec-3km.yaml)

add_library(caliber_config
  io/config.cpp
  io/config_schema.cpp
  io/datcom.cpp
  io/ork_import.cpp
  io/schema_visitors.cpp
  io/yaml_reader.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/example_config.cpp)
target_link_libraries(caliber_config PUBLIC caliber_formats caliber_aero caliber_mass
  caliber_propulsion caliber_environment PRIVATE yaml-cpp)

# The motor catalog shipped with caliber: installed under share/ beside bin/caliber, found
# from the executable's folder; a build tree finds the source tree's copy.
include(GNUInstallDirs)
set(CALIBER_CATALOG_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/caliber/motors/catalog)
file(RELATIVE_PATH CALIBER_CATALOG_FROM_BIN ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}
     ${CMAKE_INSTALL_PREFIX}/${CALIBER_CATALOG_INSTALL_DIR})
set_source_files_properties(io/motor_catalog.cpp PROPERTIES COMPILE_DEFINITIONS
  "CALIBER_INSTALLED_CATALOG_RELATIVE=\"${CALIBER_CATALOG_FROM_BIN}\";CALIBER_SOURCE_CATALOG=\"${PROJECT_SOURCE_DIR}/examples/motors/catalog\"")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/motors/catalog/
        DESTINATION ${CALIBER_CATALOG_INSTALL_DIR}
        FILES_MATCHING PATTERN "*.eng" PATTERN "*.rse")
