# ctest labels and timeouts of the test programs (CMakeLists.txt, Tests).
#   unit       : a model, a solver, a parser or a writer alone; seconds in all
#                (`ctest -L unit` is the inner loop)
#   mission    : whole flights of the WBRV mission or campaigns of them
#   process    : the rlvsim program run as a process (CLI, signals, kills)
#   validation : the NESC check cases and analytic whole-run checks
# The timeout is a hang detector, about ten times the test's time on the
# 2-core CI machine under the sanitizers (the slowest configuration CI runs).
set(RLVSIM_PROCESS_TESTS app_cli_test app_montecarlo_cli_test app_optimize_cli_test
  sim_run_reliability_run_test)
set(RLVSIM_VALIDATION_TESTS sim_generic_conservation_test sim_generic_nesc_case17_test
  sim_generic_nesc_check_cases_test sim_core_environment_config_test io_daveml_checkdata_test
  sim_daveml_nesc_f16_cases_test sim_run_daveml_job_test)
set(RLVSIM_MISSION_TESTS sim_mission_aero_envelope_test sim_mission_mission_evaluation_test
  sim_mission_point_mass_mission_test sim_mission_wbrv_mission_test
  sim_reference_ascent_optimizer_test sim_reference_trajectory_comparison_test
  sim_run_job_errors_test sim_run_reliability_bad_input_test sim_run_signal_selection_test
  sim_run_trajectory_recorder_test
  sim_campaign_campaign_dealing_test sim_campaign_campaign_file_test
  sim_campaign_campaign_test sim_campaign_dispersible_keys_test)

function(rlvsim_test_label target out_label out_timeout)
  if(target IN_LIST RLVSIM_PROCESS_TESTS)
    set(label process)
    set(timeout 1500)
  elseif(target IN_LIST RLVSIM_VALIDATION_TESTS)
    set(label validation)
    set(timeout 900)
  elseif(target IN_LIST RLVSIM_MISSION_TESTS)
    set(label mission)
    set(timeout 1500)
  else()
    set(label unit)
    set(timeout 300)
  endif()
  set(${out_label} ${label} PARENT_SCOPE)
  set(${out_timeout} ${timeout} PARENT_SCOPE)
endfunction()
