# The result tools of tools/ on synthetic result folders whose answers are known.
# Debian's /usr/bin/python3 first (it sees python3-numpy; a pyenv python3 may not).
find_program(HGMF_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(HGMF_PYTHON3 NAMES python3)
add_test(NAME tools.compare_runs
         COMMAND ${HGMF_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_compare_runs.py
                 ${PROJECT_SOURCE_DIR}/tools/compare_runs.py ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(tools.compare_runs PROPERTIES LABELS "tools" TIMEOUT 120)
