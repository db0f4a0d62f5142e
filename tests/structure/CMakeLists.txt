# The checker of the source tree's size rules (scripts/check_structure.py), on small trees made
# for it.
add_test(NAME structure.checker
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_check_structure.py)
set_tests_properties(structure.checker PROPERTIES LABELS "structure" TIMEOUT 120)
