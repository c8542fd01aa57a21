# Only our own code in the repository (check_provenance.sh says what counts
# as a copy); the self-test plants one of each kind in a scratch tree.
add_test(NAME provenance COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_provenance.sh ${PROJECT_SOURCE_DIR})
add_test(NAME provenance_selftest COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/selftest.sh)
set_tests_properties(provenance provenance_selftest PROPERTIES LABELS unit)
