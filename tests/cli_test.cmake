# End-to-end tests of the caliber command line: run the executable as a user would and
# check exit codes (0 ok, 1 failed, 2 bad usage or input), messages and files.
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

function(expect_run expected_code must_contain)
  execute_process(COMMAND ${CALIBER} ${ARGN} WORKING_DIRECTORY "${WORK_DIR}"
                  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL expected_code)
    message(FATAL_ERROR "caliber ${ARGN}: exit ${code}, expected ${expected_code}\n${out}\n${err}")
  endif()
  string(FIND "${out}${err}" "${must_contain}" found)
  if(found EQUAL -1)
    message(FATAL_ERROR "caliber ${ARGN}: output lacks '${must_contain}'\n${out}\n${err}")
  endif()
endfunction()

expect_run(0 "Subcommands" --help)
expect_run(0 "--set" sim --help)
expect_run(0 "--param" sweep --help)
expect_run(2 "A subcommand is required")
expect_run(2 "not-a-command" not-a-command)
expect_run(0 "apogee above the site" sim)
expect_run(0 "\"apogee_m\"" sim --json)
expect_run(0 "apogee above the site" sim ${SOURCE_DIR}/examples/irec-3km.yaml --integrator dopri)
expect_run(2 "rail.elevation" sim --set rail.elevation=120)
expect_run(2 "cannot open" sim missing.yaml)
expect_run(2 "cannot leave the rail" sim --set motor.thrust=100)
expect_run(0 "M1520" sim --set motor.file=${SOURCE_DIR}/examples/motors/Cesaroni_7579M1520-P.eng)

file(WRITE "${WORK_DIR}/bad.yaml" "site:\n  altitude: 1305.1 m\n  altitud: 3\nrail: {length: 5 m, elevation: 83}\n")
expect_run(2 "bad.yaml:3:3: site.altitud: unknown key" sim bad.yaml)

expect_run(0 "apogee above the site" sim --out run1 --trajectory traj.csv)
foreach(f run1/summary.json run1/trajectory.csv run1/config.resolved.yaml traj.csv)
  if(NOT EXISTS "${WORK_DIR}/${f}")
    message(FATAL_ERROR "caliber sim --out did not write ${f}")
  endif()
endforeach()
# The resolved configuration flies the same flight.
expect_run(0 "apogee above the site" sim run1/config.resolved.yaml)

expect_run(0 "wrote" sweep --param aerodynamics.cd --from 0.2 --to 0.4 --steps 3 --out sw)
file(STRINGS "${WORK_DIR}/sw/sweep.csv" rows)
list(LENGTH rows n)
if(NOT n EQUAL 4)
  message(FATAL_ERROR "sweep.csv has ${n} lines, expected a header and 3 rows")
endif()
expect_run(0 "rail.elevation" sweep --param rail.elevation --from "80 deg" --to "86 deg" --steps 4 --out sw2)
expect_run(2 "same unit" sweep --param rail.elevation --from "80 deg" --to 86 --steps 4)
expect_run(2 "unknown key" sweep --param rail.elevatoin --from 80 --to 86 --steps 2)

expect_run(0 "fins in presence of the body" aero --out aero)
foreach(f aero/aero_tables.csv aero/aero_summary.csv aero/for005.dat aero/config.resolved.yaml)
  if(NOT EXISTS "${WORK_DIR}/${f}")
    message(FATAL_ERROR "caliber aero did not write ${f}")
  endif()
endforeach()
expect_run(0 "classical Barrowman" aero --set aerodynamics.interference=classical-barrowman --out aero2)
expect_run(0 "rate derivatives taken from the beta = 0" aero --from-datcom
           ${SOURCE_DIR}/tests/data/datcom/skyward_3fin_beta_alt_sweep/for006.dat --out aero3)
expect_run(2 "not a Missile DATCOM" aero --from-datcom ${SOURCE_DIR}/README.md --out aero4)
expect_run(0 "largest 90-degree wind" fins --out fins)
foreach(f fins/margin_alpha_mach.csv fins/margin_wind_rail_exit.csv fins/margin_fin_size.csv)
  if(NOT EXISTS "${WORK_DIR}/${f}")
    message(FATAL_ERROR "caliber fins did not write ${f}")
  endif()
endforeach()

expect_run(0 "cross-range at apogee" sim --model 6dof --out six)
file(STRINGS "${WORK_DIR}/six/trajectory.csv" header LIMIT_COUNT 1)
string(FIND "${header}" "alpha_deg" has_alpha)
if(has_alpha EQUAL -1)
  message(FATAL_ERROR "6DOF trajectory lacks alpha: ${header}")
endif()
expect_run(0 "without damping" sim --model 6dof --no-damping --integrator dopri)
expect_run(0 "Adams-Bashforth 2" sim --model 6dof --integrator ab2 --set simulation.step=0.002)
expect_run(2 "6dof only" sim --no-damping)
expect_run(1 "tumbles" sim --model 6dof --set rocket.mass.cg.loaded=2.3 --set rocket.mass.cg.empty=2.3)
expect_run(0 "case3_wind10" response --out resp)
if(NOT EXISTS "${WORK_DIR}/resp/response_summary.csv")
  message(FATAL_ERROR "caliber response did not write its summary")
endif()

# The example's 2DOF optimum is in the framework's 1-2 cal band; a 1-1.2 cal band is not, and
# the tool says what would make it feasible.
expect_run(0 "FEASIBLE design" optimize --no-verify --out opt0)
expect_run(1 "upper static-margin limit would have to be" optimize --no-verify
           --set requirements.static_margin_max=1.2 --out opt1)
expect_run(0 "FEASIBLE design" optimize --set aerodynamics.cd=build-up --set requirements.static_margin_max=3.5
           --solver ipopt --stats --out opt2)
expect_run(0 "apogee above the site" sim opt2/design.yaml)
expect_run(0 "6DOF verification" optimize --set aerodynamics.cd=build-up --set requirements.static_margin_max=3.5 --out opt3)
expect_run(2 "optimization.solver" optimize --set optimization.solver=newton)
# The max-probability objective (issue 15) without the design's own uncertainty model flies the
# framework's "everything" study about the design, as caliber mc does, and says so.
expect_run(0 "under the framework's \"everything\" study" optimize --set optimization.objective=max-probability
           --set optimization.samples=200 --set monte_carlo.samples=200 --out opt_robust)
if(NOT EXISTS "${WORK_DIR}/opt_robust/robust.json")
  message(FATAL_ERROR "caliber optimize with max-probability did not write robust.json")
endif()
expect_run(0 "empty mass keeping the apogee in the band" derive --impulse-points 4 --mass-points 3 --out der)
if(NOT EXISTS "${WORK_DIR}/der/mass_intervals.csv")
  message(FATAL_ERROR "caliber derive did not write mass_intervals.csv")
endif()

# Monte Carlo: a run, an interrupted run resumed to the same numbers, a replay, errors.
expect_run(0 "probability of meeting the requirements" mc --study ${SOURCE_DIR}/studies/mc_everything.yaml -n 40 --threads 2 --out mc_full)
file(MAKE_DIRECTORY "${WORK_DIR}/mc_cut")
file(STRINGS "${WORK_DIR}/mc_full/samples.csv" lines)
list(SUBLIST lines 0 21 kept)
list(JOIN kept "\n" kept_text)
file(WRITE "${WORK_DIR}/mc_cut/samples.csv" "${kept_text}\n12,ok,\"\",1.5")  # the last line was cut mid-row
file(COPY "${WORK_DIR}/mc_full/samples.id" DESTINATION "${WORK_DIR}/mc_cut")  # what the rows belong to
expect_run(0 "20 resumed" mc --study ${SOURCE_DIR}/studies/mc_everything.yaml -n 40 --out mc_cut --resume)
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORK_DIR}/mc_full/summary.json" "${WORK_DIR}/mc_cut/summary.json"
                RESULT_VARIABLE differ)
if(differ)
  message(FATAL_ERROR "a resumed Monte Carlo run does not reproduce the uninterrupted one")
endif()
expect_run(0 "6DOF flight of the sample" mc --study ${SOURCE_DIR}/studies/mc_everything.yaml --replay 7 --out mc_replay)
# Without a study: the framework's "everything" group about the design (issue 16).
expect_run(0 "study everything" mc -n 8 --model 2dof --out mc_default)

# Units for the user: --units (or units: in the file) for what is printed; the files stay SI.
expect_run(0 "ft/s" sim --units imperial)
expect_run(0 "\"apogee_m\"" sim --json --units imperial)
expect_run(0 "apogee above the site [ft]" mc -n 4 --model 2dof --units imperial --out mc_imperial)
file(READ "${WORK_DIR}/mc_imperial/summary.csv" mc_imperial_csv)
string(FIND "${mc_imperial_csv}" "apogee_m,m," found)
if(found EQUAL -1)
  message(FATAL_ERROR "summary.csv with --units imperial is not SI:\n${mc_imperial_csv}")
endif()
expect_run(0 "apogee 9842.5 +- 328.1 ft" optimize --no-verify --units imperial --out opt_imperial)
expect_run(0 "ft/s" sim --set units=imperial)
expect_run(0 "free flight at 328.08 ft/s" response --units imperial --out resp_imperial)
expect_run(2 "--units: metric not in" sim --units metric)
expect_run(2 "units" sim --set units=metric)
expect_run(0 "inertia.loaded.pitch nominal +- N(0, 10 % of nominal)" mc -n 8 --model 2dof --out mc_default)
expect_run(0 "2DOF" mc --study ${SOURCE_DIR}/studies/mc_propulsion.yaml -n 20 --model 2dof --out mc2)

# MPI: two ranks produce exactly the single-process results (when built with MPI).
find_program(MPIRUN mpirun)
execute_process(COMMAND ldd ${CALIBER} OUTPUT_VARIABLE libs)
string(FIND "${libs}" "libmpi" has_mpi)
if(MPIRUN AND NOT has_mpi EQUAL -1)
  execute_process(COMMAND ${MPIRUN} --allow-run-as-root --oversubscribe -np 2 ${CALIBER} mc
                          --study ${SOURCE_DIR}/studies/mc_everything.yaml -n 40 --out mc_mpi
                  WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "mpirun -np 2 caliber mc failed: ${out}\n${err}")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORK_DIR}/mc_full/summary.json" "${WORK_DIR}/mc_mpi/summary.json"
                  RESULT_VARIABLE differ)
  if(differ)
    message(FATAL_ERROR "the 2-rank MPI run differs from the single-process run")
  endif()
  message(STATUS "MPI 2-rank run matches the single-process run")
endif()

# The motor catalog: the shipped one, filters, CSV, a folder with a bad file, bad usage.
expect_run(0 "--diameter" motors --help)
expect_run(0 "4263-L1350-CS-P" motors --class L --diameter 75mm)
expect_run(0 "M1520-BS" motors --impulse 4000..8000Ns --diameter "98 mm" --csv motors.csv)
file(STRINGS "${WORK_DIR}/motors.csv" motor_rows)
list(LENGTH motor_rows n)
if(NOT n EQUAL 6)
  message(FATAL_ERROR "motors.csv has ${n} lines, expected a header and 5 motors")
endif()
file(MAKE_DIRECTORY "${WORK_DIR}/cat")
file(COPY "${SOURCE_DIR}/examples/motors/catalog/Loki_L930-LW.eng" DESTINATION "${WORK_DIR}/cat")
file(WRITE "${WORK_DIR}/cat/bad.eng" "X 29 124 0 0.05 0.1 AT\n0.1 10\nnan 3\n")
expect_run(0 "bad.eng:3:1: expected a data line" motors --catalog cat)
expect_run(2 "runs backwards" motors --class M..K)
expect_run(2 "unknown unit" motors --diameter "75 furlong")
expect_run(2 "not a folder" motors --catalog no_such_folder)

# The main job, with a small Monte Carlo.
expect_run(0 "wrote" design --set monte_carlo.samples=64 --set monte_carlo.seed=9 --threads 2 --out job)
# The job's Monte Carlo honours monte_carlo.samples and monte_carlo.seed (issue 10, defect 3).
file(READ "${WORK_DIR}/job/mc/summary.json" job_json)
string(JSON job_samples GET "${job_json}" samples)
string(JSON job_seed GET "${job_json}" seed)
if(NOT job_samples EQUAL 64 OR NOT job_seed EQUAL 9)
  message(FATAL_ERROR "caliber design ran ${job_samples} samples with seed ${job_seed}, not 64 and 9")
endif()
foreach(f report.html report.md design.yaml config.resolved.yaml profile.svg mc/samples.csv derive/requirement_map.csv)
  if(NOT EXISTS "${WORK_DIR}/job/${f}")
    message(FATAL_ERROR "caliber design did not write ${f}")
  endif()
endforeach()
file(READ "${WORK_DIR}/job/report.html" html)
string(FIND "${html}" "src=\"http" external)
if(NOT external EQUAL -1)
  message(FATAL_ERROR "report.html refers to an external resource; it must open offline")
endif()

# The real flights to landing, with their map; an OpenRocket design imported and flown.
expect_run(0 "landing point along the rail direction" sim ${SOURCE_DIR}/examples/ndrt_2020.yaml --out ndrt)
foreach(f ndrt/descent.csv ndrt/flight.kml)
  if(NOT EXISTS "${WORK_DIR}/${f}")
    message(FATAL_ERROR "caliber sim --out of a flight to landing did not write ${f}")
  endif()
endforeach()
expect_run(0 "wrote imported/printable.yaml" import
  ${SOURCE_DIR}/tests/data/openrocket/3D_printable_nose_cone_and_fins.ork
  --config da326836-0959-4c94-bcd5-49dee07235a4 --motor ${SOURCE_DIR}/examples/motors/Estes_A8.eng
  -o imported/printable.yaml)
expect_run(0 "landing point" sim imported/printable.yaml)
expect_run(2 "--motor FILE" import ${SOURCE_DIR}/tests/data/openrocket/3D_printable_nose_cone_and_fins.ork)
expect_run(2 "stage" import ${SOURCE_DIR}/tests/data/openrocket/Two_stage_high_power_rocket.ork)
# Issue 13's reproducers end to end: a clear error and its exit code, never a NaN result.
set(fz ${SOURCE_DIR}/tests/data/fuzz)
expect_run(2 "expected a force in (0, 1e+07] N" sim --set motor.thrust=1e300N)
expect_run(2 "rocket.mass.empty: expected a mass in [0.001, 100000] kg" sim
           --set "rocket.mass.empty=1e-300 kg")
expect_run(2 "rocket.diameter: expected a length in [0.005, 2] m" sim --set rocket.diameter=1e-300)
expect_run(2 "expected a number in (0, 5], got '1e300'" sim --set aerodynamics.cd=1e300)
expect_run(2 "from 0 to 1e+08, got '1e20'" sim --set motor.file=${fz}/motor/point_1e20.eng)
expect_run(2 "at most 5, got '1e300'" sim --set aerodynamics.cd_file=${fz}/drag/cd_1e300.csv)
expect_run(2 "got 'inf'" sim --model 6dof --set aerodynamics.tables=${fz}/aero_tables/inf_cell.csv)
expect_run(1 "the 6DOF state became non-finite in free flight" sim --model 6dof
           --set simulation.step=1)
expect_run(1 "a shorter simulation.step or the dopri integrator" sim --model 6dof
           --set simulation.step=0.5)
expect_run(0 "apogee above the site" sim --model 6dof --integrator dopri
           --set simulation.tolerance=1e-4)

# Outputs that cannot be written (issue 13): exit 1 and the file named, never a claim.
function(expect_stdout_full)
  execute_process(COMMAND ${CALIBER} ${ARGN} WORKING_DIRECTORY "${WORK_DIR}"
                  OUTPUT_FILE /dev/full RESULT_VARIABLE code ERROR_VARIABLE err)
  if(NOT code EQUAL 1)
    message(FATAL_ERROR "caliber ${ARGN} > /dev/full: exit ${code}, expected 1\n${err}")
  endif()
  string(FIND "${err}" "standard output: cannot write: No space left on device" found)
  if(found EQUAL -1)
    message(FATAL_ERROR "caliber ${ARGN} > /dev/full does not name the standard output: ${err}")
  endif()
endfunction()
expect_stdout_full(sim)
expect_stdout_full(sim --json)
expect_stdout_full(--help)
expect_stdout_full(config-reference)
expect_stdout_full(sim --out full_out)
# A file-size limit (ulimit -f: 2 blocks of 512 bytes in POSIX sh) is smaller than every file
# `caliber sim --out` writes: the first one fails, is named, and is not left half written.
find_program(SH sh)
if(SH)
  execute_process(COMMAND ${SH} -c "ulimit -f 2 && exec \"$0\" \"$@\"" ${CALIBER} sim --out limited
                  WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE code OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT code EQUAL 1)
    message(FATAL_ERROR "caliber sim under a file-size limit: exit ${code}, expected 1\n${out}\n${err}")
  endif()
  string(FIND "${err}" "limited/config.resolved.yaml: cannot write: File too large" found)
  string(FIND "${out}" "wrote" claimed)
  if(found EQUAL -1 OR NOT claimed EQUAL -1 OR EXISTS "${WORK_DIR}/limited/config.resolved.yaml")
    message(FATAL_ERROR "caliber sim under a file-size limit: ${out}\n${err}")
  endif()
endif()

# An --out with a quote and a semicolon runs no command (issue 10, defect 10; issue 13).
# (Semicolons escaped for CMake's argument lists; the program receives q';touch INJECTED;'.)
set(hostile "q';touch INJECTED;'")
expect_run(0 "wrote" sweep --param aerodynamics.cd --from 0.2 --to 0.3 --steps 2
           --out "q'\;touch INJECTED\;'")
if(EXISTS "${WORK_DIR}/INJECTED" OR EXISTS "${WORK_DIR}/${hostile}/INJECTED")
  message(FATAL_ERROR "an --out directory name ran a shell command")
endif()
find_program(GNUPLOT gnuplot)
if(GNUPLOT AND NOT EXISTS "${WORK_DIR}/${hostile}/sweep.png")
  message(FATAL_ERROR "gnuplot did not plot into ${hostile}")
endif()

# A study name with quotes and a backslash survives in summary.json (issue 10, defect 9).
file(WRITE "${WORK_DIR}/quoted_study.yaml"
     "monte_carlo:\n  name: 'the \"quoted\" \\\\ study'\n  model: 2dof\n  parameters:\n    wind.speed: {distribution: normal, mean: 0 m/s, sd: 2 m/s}\n")
expect_run(0 "study the \"quoted\"" mc --study quoted_study.yaml -n 10 --out mc_quoted)
file(READ "${WORK_DIR}/mc_quoted/summary.json" quoted_json)
string(JSON quoted_name GET "${quoted_json}" study)
if(NOT quoted_name STREQUAL "the \"quoted\" \\\\ study")
  message(FATAL_ERROR "summary.json's study name is '${quoted_name}'")
endif()

# A malformed number in samples.csv on --resume: exit 2 with file, line and column (defect 7).
file(STRINGS "${WORK_DIR}/mc_full/samples.csv" mc_lines LIMIT_COUNT 3)
list(GET mc_lines 0 mc_header)
list(GET mc_lines 1 mc_row1)
list(GET mc_lines 2 mc_row2)
string(REGEX REPLACE "^([0-9]+,[a-z]+,\"[^\"]*\",)[^,]*" "\\1abc" mc_bad "${mc_row2}")
file(MAKE_DIRECTORY "${WORK_DIR}/mc_bad")
file(WRITE "${WORK_DIR}/mc_bad/samples.csv" "${mc_header}\n${mc_row1}\n${mc_bad}\n")
file(COPY "${WORK_DIR}/mc_full/samples.id" DESTINATION "${WORK_DIR}/mc_bad")
expect_run(2 "samples.csv:3:" mc --study ${SOURCE_DIR}/studies/mc_everything.yaml -n 40 --out mc_bad --resume)
expect_run(2 "(wind.speed_m_s), got 'abc'" mc --study ${SOURCE_DIR}/studies/mc_everything.yaml -n 40 --out mc_bad --resume)

# Choosing a motor from a catalog: the ranking, the chosen motor flown as it is, and --top's range.
expect_run(0 "chosen: M1520-BS" optimize --set motor.catalog.folder=${SOURCE_DIR}/tests/data/motors/toy_catalog
           --set requirements.static_margin_max=2.5 --out catalog)
if(NOT EXISTS "${WORK_DIR}/catalog/catalog_ranking.csv")
  message(FATAL_ERROR "caliber optimize with a catalog did not write catalog_ranking.csv")
endif()
expect_run(2 "--top" optimize --top 0)
expect_run(2 "motor.catalog.class" optimize --set motor.catalog.class=K..Mx)
