# End-to-end tests of the hstdyn command, and of the installed CMake package.
if(NOT TARGET hstdyn_cli)
  return()
endif()

if(HSTDYN_PYTHON)
  foreach(case IN ITEMS run_outputs determinism existing_dir bad_file bad_set bad_paths
                        solver_failure info track spectrum)
    add_test(NAME cli_${case}
             COMMAND ${HSTDYN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.py
                     $<TARGET_FILE:hstdyn_cli> ${PROJECT_SOURCE_DIR} ${case})
    set_tests_properties(cli_${case} PROPERTIES TIMEOUT 120 LABELS cli)
  endforeach()
  foreach(case IN ITEMS refused_targets bad_output_paths force during_run file_outputs hostile_inputs
                    write_errors symlinks)
    add_test(NAME cli_safety_${case}
             COMMAND ${HSTDYN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/output_safety_test.py
                     $<TARGET_FILE:hstdyn_cli> ${PROJECT_SOURCE_DIR} ${case})
    set_tests_properties(cli_safety_${case} PROPERTIES TIMEOUT 180 LABELS "cli;safety")
  endforeach()
  # The bad-input suite: one test per category, each running its table of cases (bad_input_test.py
  # says what each checks); cli_bad_input_count fails if the tables shrink below their counts.
  foreach(category IN ITEMS yaml semantics vehicle set output signals spectrum track sweep_files analyses
                          sweep_plan count)
    add_test(NAME cli_bad_input_${category}
             COMMAND ${HSTDYN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_test.py
                     $<TARGET_FILE:hstdyn_cli> ${PROJECT_SOURCE_DIR} ${category})
    set_tests_properties(cli_bad_input_${category} PROPERTIES TIMEOUT 300 LABELS "cli;bad_input")
  endforeach()
  # Faults of the environment: each case mounts small tmpfs file systems, so it needs root; run
  # otherwise, it says why it is skipped and exits with 77.
  foreach(case IN ITEMS run_full_disk sweep_full_staging sweep_full_runs sweep_full_last)
    add_test(NAME cli_env_${case}
             COMMAND ${HSTDYN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/env_fault_test.py
                     $<TARGET_FILE:hstdyn_cli> ${PROJECT_SOURCE_DIR} ${case})
    set_tests_properties(cli_env_${case} PROPERTIES TIMEOUT 180 LABELS "cli;env_fault" SKIP_RETURN_CODE 77)
  endforeach()
  foreach(case IN ITEMS run_list run_id curves outputs determinism bad_input export several_faults)
    add_test(NAME cli_sweep_${case}
             COMMAND ${HSTDYN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/sweep_test.py
                     $<TARGET_FILE:hstdyn_cli> ${PROJECT_SOURCE_DIR} ${case})
    set_tests_properties(cli_sweep_${case} PROPERTIES TIMEOUT 300 LABELS "cli;sweep")
  endforeach()
  # sweep export and merge onto a full disk (a tmpfs it mounts: skipped, exit 77, when not root).
  add_test(NAME cli_env_export
           COMMAND ${HSTDYN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/env_fault_export_test.py
                   $<TARGET_FILE:hstdyn_cli> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli_env_export PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77 LABELS "cli;sweep;env_fault")
endif()

# A single-node Slurm cluster runs a sweep as a job array (needs root, Slurm and munge).
find_program(HSTDYN_SLURMCTLD slurmctld PATHS /usr/sbin)
if(HSTDYN_PYTHON AND HSTDYN_SLURMCTLD)
  add_test(NAME cli_sweep_slurm
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:hstdyn_cli> ${PROJECT_SOURCE_DIR}
                   ${HSTDYN_PYTHON})
  set_tests_properties(cli_sweep_slurm PROPERTIES TIMEOUT 300 LABELS "cli;sweep;slurm" RUN_SERIAL TRUE)
elseif(HSTDYN_REQUIRE_ALL_TESTS)
  message(FATAL_ERROR "No Slurm (slurmctld): the cluster test cannot run (scripts/setup-test.sh installs it)")
endif()

# Installs the build into a temporary prefix, then builds and runs tests/consumer against it.
add_test(NAME cli_consumer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${CMAKE_COMMAND} ${CMAKE_GENERATOR} ${CMAKE_CXX_COMPILER}
                 "$<CONFIG>" ${CMAKE_MAKE_PROGRAM})
set_tests_properties(cli_consumer PROPERTIES TIMEOUT 300 LABELS cli)
