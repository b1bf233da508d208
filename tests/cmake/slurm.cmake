# CTest entry `slurm_sweep` (label slurm): `lpctl sweep --emit slurm` run on a real single-node
# Slurm cluster (munged, slurmctld, slurmd started and stopped by tests/slurm/slurm-sweep.sh).
# Skipped (exit 77) with the reason where the packages are absent or the test is not root.
if(TARGET lpctl)
  add_test(NAME slurm_sweep
    COMMAND ${PROJECT_SOURCE_DIR}/tests/slurm/slurm-sweep.sh $<TARGET_FILE:lpctl>
            ${CMAKE_CURRENT_BINARY_DIR}/slurm-work)
  # RUN_SERIAL: the job array and the local sweep both want the two cores.
  set_tests_properties(slurm_sweep PROPERTIES LABELS "slurm" TIMEOUT 180 SKIP_RETURN_CODE 77
                       RUN_SERIAL TRUE)
endif()
