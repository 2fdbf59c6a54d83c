# Read by ctest after the discovered tests (TEST_INCLUDE_FILES in tests/CMakeLists.txt): a
# COST, about the test's seconds on one core of the 2-core CI machine, for the tests long
# enough to end the suite alone if they started late. ctest starts the costliest first.
set_tests_properties(SphereRotation.TorqueFreeSphereInShearTurnsAtHalfTheShearRate
                     PROPERTIES COST 600)
set_tests_properties(
  ChainRheology.AFieldTurningTheChainWithTheShearThinsTheSuspensionAndAgainstItThickens
  PROPERTIES COST 190)
