# One fuzz target per reader (issue 13), each a libFuzzer entry point in fuzz_<name>.cpp.
# With CALIBER_FUZZ (clang, scripts/fuzz.sh): libFuzzer executables under ASan + UBSan.
# Otherwise: the same entry points with replay_main.cpp, run by ctest over the seed corpus
# (examples/, tests/data/) and the reproducers of tests/data/fuzz/<name>/.
set(seeds_motor ${PROJECT_SOURCE_DIR}/examples/motors ${PROJECT_SOURCE_DIR}/tests/data/formats)
set(seeds_drag ${PROJECT_SOURCE_DIR}/tests/data/formats ${PROJECT_SOURCE_DIR}/tests/data/rasaero_like.csv)
set(seeds_aero_tables ${PROJECT_SOURCE_DIR}/tests/data/fuzz/seeds/aero_tables)
set(seeds_datcom ${PROJECT_SOURCE_DIR}/tests/data/datcom)
set(seeds_atmosphere ${PROJECT_SOURCE_DIR}/tests/data/atmosphere)
set(seeds_ork ${PROJECT_SOURCE_DIR}/tests/data/openrocket)
set(seeds_config ${PROJECT_SOURCE_DIR}/examples/irec-3km.yaml ${PROJECT_SOURCE_DIR}/tests/data/config
    ${PROJECT_SOURCE_DIR}/tests/data/datcom/skyward_3fin_beta_alt_sweep/skyward.yaml)
set(seeds_set ${PROJECT_SOURCE_DIR}/tests/data/fuzz/seeds/set)

set(CALIBER_FUZZ_TARGETS motor drag aero_tables datcom atmosphere ork config set
    CACHE INTERNAL "fuzz targets")
foreach(name IN LISTS CALIBER_FUZZ_TARGETS)
  if(CALIBER_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${name} fuzz_${name}.cpp replay_main.cpp)
    set(reproducers "")
    if(IS_DIRECTORY ${PROJECT_SOURCE_DIR}/tests/data/fuzz/${name})
      set(reproducers ${PROJECT_SOURCE_DIR}/tests/data/fuzz/${name})
    endif()
    add_test(NAME fuzz_${name} COMMAND fuzz_${name} ${seeds_${name}} ${reproducers})
  endif()
  target_link_libraries(fuzz_${name} PRIVATE caliber_sim)
  target_compile_definitions(fuzz_${name} PRIVATE CALIBER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # The seed files and folders for scripts/fuzz.sh, one per line, the reproducers last.
  set(seed_list ${seeds_${name}})
  if(IS_DIRECTORY ${PROJECT_SOURCE_DIR}/tests/data/fuzz/${name})
    list(APPEND seed_list ${PROJECT_SOURCE_DIR}/tests/data/fuzz/${name})
  endif()
  string(REPLACE ";" "\n" seed_lines "${seed_list}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/seeds_${name}.txt "${seed_lines}\n")
endforeach()
