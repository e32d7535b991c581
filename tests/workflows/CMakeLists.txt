# tests/workflows: the material library (workflows/Snakefile, scripts/library.sh) with the real
# tools; the Snakemake venv (PyPI, pinned) is a fixture made once in the build tree.
#   library_local   --cores on this machine: bytes of the hand-run chain, a failure isolated, keep, re-run
#   library_slurm   a one-node Slurm started by hand (label slurm; only as root with Slurm installed)
set(workflow_venv ${CMAKE_BINARY_DIR}/snakemake-venv)
add_test(NAME library_snakemake_venv COMMAND bash ${CMAKE_SOURCE_DIR}/workflows/setup_venv.sh ${workflow_venv})
set_tests_properties(library_snakemake_venv PROPERTIES FIXTURES_SETUP snakemake_venv TIMEOUT 600)
add_test(NAME library_local
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/library_local_test.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR} ${workflow_venv})
set_tests_properties(library_local PROPERTIES FIXTURES_REQUIRED snakemake_venv TIMEOUT 600
                     PASS_REGULAR_EXPRESSION "1 passed, 0 failed")

find_program(BTFCUT_SLURMCTLD slurmctld)
find_program(BTFCUT_MUNGED munged)
execute_process(COMMAND id -u OUTPUT_VARIABLE uid OUTPUT_STRIP_TRAILING_WHITESPACE)
if(BTFCUT_SLURMCTLD AND BTFCUT_MUNGED AND uid STREQUAL "0")
  add_test(NAME library_slurm
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/library_slurm_test.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR} ${workflow_venv})
  # RUN_SERIAL: the cluster takes the machine-wide Slurm ports and every core.
  set_tests_properties(library_slurm PROPERTIES FIXTURES_REQUIRED snakemake_venv TIMEOUT 600 LABELS slurm RUN_SERIAL TRUE
                       PASS_REGULAR_EXPRESSION "1 passed, 0 failed")
endif()
