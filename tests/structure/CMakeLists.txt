# The source tree's size rules (scripts/check_structure.py): the checker on small trees made
# for it.
add_test(NAME structure.checker
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_check_structure.py)
set_tests_properties(structure.checker PROPERTIES LABELS "structure" TIMEOUT 120)
# The tree itself: no source file over 400 lines, no function over 80 (tests excepted).
add_test(NAME structure.size_limits
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_structure.py ${PROJECT_SOURCE_DIR})
set_tests_properties(structure.size_limits PROPERTIES LABELS "structure" TIMEOUT 120)
