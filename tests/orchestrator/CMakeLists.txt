# The orchestrator (issue 6): validation messages, planning, coupled and standalone runs,
# failures, swapped solvers, sweeps.
set(orch $<TARGET_FILE:orchestrator>)
add_test(NAME orchestrator_bad_cases
  COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_bad_cases.py ${orch} ${ASP_CASES}/bad/orchestrator)
add_test(NAME orchestrator_plans_only_what_the_scene_needs
  COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_plans.py ${orch} ${ASP_CASES}/plan)
add_test(NAME orchestrator_run_coupled_membranes
  COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_run.py ${orch} ${ASP_CASES}/coupling/membranes3.yaml
          ${ASP_RUNS}/orch_membranes3 --participants patch0,patch1,patch2
          --expect "summary['coupling']['converged_windows'] == 4"
          --expect "summary['metrics']['patch1_rel_error_1'] < 1e-8"
          --plots coupling_iterations.png)
add_test(NAME orchestrator_run_standalone_solid
  COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_run.py ${orch} ${ASP_CASES}/verify/beam_vibration.yaml
          ${ASP_RUNS}/orch_beam --participants solid_solver --set time.end=0.5
          --expect "summary['metrics']['energy_drift'] < 0.01" --plots tip_uy.png,energy.png)
add_test(NAME orchestrator_swapped_solid_converges
  COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_run.py ${orch} ${ASP_CASES}/coupling/elastic_tube.yaml
          ${ASP_RUNS}/orch_swap --participants fluid,solid --set participants.solid.executable=tube_solid_alt
          --expect "summary['coupling']['converged_windows'] == 100"
          --expect "abs(summary['metrics']['fluid_pressure_mid'] + 199.78) < 0.05")
foreach(victim fluid solid)
  add_test(NAME orchestrator_participant_killed_${victim}
    COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_orchestrator_failure.py ${orch}
            ${ASP_CASES}/coupling/elastic_tube.yaml ${ASP_RUNS}/orch_kill_${victim} --kill ${victim})
endforeach()
add_test(NAME orchestrator_interrupted
  COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_orchestrator_failure.py ${orch}
          ${ASP_CASES}/coupling/elastic_tube.yaml ${ASP_RUNS}/orch_interrupt --interrupt)
# A hang-up is an interrupt; the orchestrator killed takes its participants with it (issue 25, 3).
add_test(NAME orchestrator_hangup
  COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_orchestrator_failure.py ${orch}
          ${ASP_CASES}/coupling/elastic_tube.yaml ${ASP_RUNS}/orch_hangup --hangup)
add_test(NAME orchestrator_killed_takes_participants_along
  COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_orchestrator_failure.py ${orch}
          ${ASP_CASES}/coupling/elastic_tube.yaml ${ASP_RUNS}/orch_killed --kill-orchestrator)
add_test(NAME orchestrator_sweep
  COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_sweep.py ${orch} ${ASP_CASES}/coupling/membranes.yaml
          ${ASP_RUNS}/orch_sweep)
asperity_failure_test(orchestrator_coupled_scene_needs_coupling 2 "this scene couples upper \\(solid_solver\\), lower \\(solid_solver\\), contact \\(contact_broker\\). it needs a 'coupling:' section"
  ${orch} run ${ASP_CASES}/plan/blocks_in_contact.yaml --out ${ASP_RUNS}/orch_needs_coupling --force)
asperity_failure_test(orchestrator_unknown_command 2 "unknown command 'rnu'. did you mean 'run'"
  ${orch} rnu x.yaml)
# Every verification case validates, also those only bench/ runs (CFD3, 2D-2, the long FSI states).
file(GLOB verify_cases ${ASP_CASES}/verify/*.yaml)
foreach(case ${verify_cases})
  get_filename_component(stem ${case} NAME_WE)
  add_test(NAME case_validates_${stem} COMMAND ${orch} validate ${case})
endforeach()
# Every executable answers --help and --version (issue 25, item 12); ./asperity as well.
add_test(NAME every_executable_answers_help_and_version
  COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_help_version.py ${orch} $<TARGET_FILE:solid_solver>
          $<TARGET_FILE:fluid_solver> $<TARGET_FILE:poro_solver> $<TARGET_FILE:contact_broker>
          $<TARGET_FILE:contact_monolithic> $<TARGET_FILE:fpi_monolithic> $<TARGET_FILE:case_docs>
          $<TARGET_FILE:membrane_participant>
          $<TARGET_FILE:tube_participant> $<TARGET_FILE:tube_solid_alt> $<TARGET_FILE:bench_contact>
          $<TARGET_FILE:bench_coupling> $<TARGET_FILE:bench_fluid> $<TARGET_FILE:bench_poro>
          $<TARGET_FILE:bench_solid_assembly> ${CMAKE_SOURCE_DIR}/asperity)
# Run directories (issue 25, item 2): unique default names, an existing run directory only with
# --force, and --force never empties a directory that is not a run's.
add_test(NAME orchestrator_run_directories
  COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_run_dirs.py ${orch} ${ASP_CASES}/coupling/membranes.yaml)
# validate runs the checks run does (issue 25, item 7), and an error in a --set value names the
# --set argument, not a line of the file.
asperity_failure_test(validate_set_value_error 2
  "^--set 'bodies.beam.material.E=abc': error: case.bodies\\[beam\\].material.E must be a number"
  ${orch} validate ${ASP_CASES}/verify/beam_vibration.yaml --set bodies.beam.material.E=abc)
asperity_failure_test(validate_dynamic_without_density 2
  "beam_vibration.yaml:[0-9]+:[0-9]+: error: body 'beam': a dynamic run needs material.density > 0"
  ${orch} validate ${ASP_CASES}/verify/beam_vibration.yaml --set bodies.beam.material.density=0)
asperity_failure_test(validate_misspelt_executable 2
  "^--set 'participants.solid.executable=tube_participnt': error: participant 'solid': program 'tube_participnt' was not found"
  ${orch} validate ${ASP_CASES}/coupling/elastic_tube.yaml --set participants.solid.executable=tube_participnt)
# A restart from a run of another scene is refused with what differs (issue 25, item 5).
add_test(NAME orchestrator_restart_of_another_scene_refused
  COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_restart_fingerprint.py ${orch}
          ${ASP_CASES}/coupling/tied_blocks.yaml ${ASP_RUNS}/restart_fingerprint)
# sweep --metric of a metric the runs do not have is an error, before the other variants run.
asperity_failure_test(sweep_unknown_metric 2
  "sweep --metric 'nonexist': the runs have no such metric .metrics: "
  ${orch} sweep ${ASP_CASES}/coupling/tied_blocks.yaml --set time.end=1,1.5 --metric nonexist
  --out ${ASP_RUNS}/sweep_unknown_metric --force)
# The case-file fuzzer (issue 25; bench/robustness/fuzz_cases.py runs >= 1000): mutants of every
# case through validate, each answered with ok or a message, none crashing or hanging.
add_test(NAME validate_survives_fuzzed_cases
  COMMAND ${ASPERITY_PYTHON} ${CMAKE_SOURCE_DIR}/bench/robustness/fuzz_cases.py ${orch} --count 200 --seed 3
          --out ${ASP_RUNS}/fuzz)
# Kill trials (issue 25; bench/robustness/kill_trials.py runs 20): a random participant of a
# three-process run killed by TERM or KILL at a random time; everyone gone within 5 s, the
# summary names it, the HDF5 files read, the last restart state continues.
add_test(NAME orchestrator_kill_trials
  COMMAND ${ASPERITY_PYTHON} ${CMAKE_SOURCE_DIR}/bench/robustness/kill_trials.py ${orch}
          ${ASP_CASES}/verify/wet_patch_drained.yaml --trials 3 --seed 2 --out ${ASP_RUNS}/kill_trials
          --end 30 --restart-end 40 --window-s 2.5)
# What a person looks at (issue 25, items 10 and 11): `plot` lists its pictures, every axis has a
# unit, studies and single-step verification runs get their plots, solids and contact interfaces
# open deformed in ParaView, and a restarted run is one time series with the run it continues.
add_test(NAME views_cook_study
  COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_views.py ${orch} ${ASP_CASES}/verify/cook_membrane.yaml
          ${ASP_RUNS}/views_cook --figures study_tip_uy.png,reference_errors.png,membrane_final.png)
add_test(NAME views_schaefer_turek
  COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_views.py ${orch} ${ASP_CASES}/verify/schaefer_turek_2d1.yaml
          ${ASP_RUNS}/views_st --figures reference_errors.png,fluid_final.png --fluid-only)
add_test(NAME views_contact_restart_joined
  COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_views.py ${orch} ${ASP_CASES}/verify/contact_liftoff.yaml
          ${ASP_RUNS}/views_liftoff --interface touch --restart-at 1.0
          --figures coupling_residuals.png,coupling_time.png,contact_touch_force.png)
asperity_failure_test(orchestrator_plot_refuses_a_folder_that_is_not_a_run 2
  "plot: '.*' is not a run directory \\(it has no summary.json or case.yaml\\)"
  ${orch} plot ${ASP_CASES}/verify)
