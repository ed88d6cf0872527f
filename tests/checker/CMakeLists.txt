morphcheck_add_test(checker_test
  SOURCES fault_free_test.cpp competition_test.cpp faults_test.cpp mutation_test.cpp closed_site_test.cpp
          engine_test.cpp trace_test.cpp world_test.cpp mirror_symmetry_test.cpp property_tables_test.cpp
          by_construction_test.cpp core_outputs_test.cpp docking_give_up_test.cpp
  LIBS morphcheck::checker morphcheck::reports morphcheck::organisms morphcheck::properties
  LABELS checker
  # Sweeps over shapes and organism 2 at K = 2 under faults: seconds to minutes each.
  SLOW Faults.HardenedHoldsForEveryOpenShapeUpToFiveRobotsUnderEveryFault
       Faults.HardenedToleratesEveryFaultWithACompetitorOnOrganism2
       World.HardenedHoldsWithBodiesAndStaleCopies
       Competition.HardenedHoldsWhereThePaperFails Competition.PaperWithThreeCompetitorsPinned
       Competition.PaperLockCanCloseOnARobotThatWasJostledAway
       MirrorSymmetry.MultipleEntriesGrowsAShapeAndItsMirrorImageAlike
       Engine.ThreadCountChangesNeitherStatesNorVerdictsNorTraces)

morphcheck_add_test(check_cli_test
  SOURCES check_cli_test.cpp ../cli/run_command.cpp
  LIBS nlohmann_json::nlohmann_json fmt::fmt
  LABELS cli)
target_include_directories(check_cli_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../cli)

morphcheck_add_test(liveness_test
  SOURCES liveness_toy_test.cpp liveness_protocol_test.cpp liveness_random_test.cpp liveness_single_pass_test.cpp
  LIBS morphcheck::checker morphcheck::organisms morphcheck::properties
  LABELS checker liveness
  SLOW LivenessProtocol.HardenedVariantFinishesUnderItsFairness)
# liveness_protocol_test.cpp reads the process's memory as the checker does (memory_budget.hpp).
target_include_directories(liveness_test PRIVATE ${PROJECT_SOURCE_DIR}/checker/src)

# The Z3 engine: drift guard and agreement with the explicit engine (docs/z3-engine.md).
morphcheck_add_test(symbolic_test
  SOURCES symbolic_drift_test.cpp symbolic_agreement_test.cpp symbolic_invariant_test.cpp symbolic_strengthen_test.cpp
          symbolic_seeds_test.cpp combined_test.cpp
  LIBS morphcheck::checker morphcheck::organisms fmt::fmt
  LABELS checker z3
  # The agreement sample and the drift guard are matrices of Z3 runs.
  SLOW SymbolicAgreement.SampleOfTheMatrix Instances/SymbolicDrift.* Instances/SymbolicInvariant.*
       SymbolicStrengthen.NeverProvesWhatAMutantViolates SymbolicStrengthen.ProvesWhatSpacerLeftOpen
       SymbolicInvariantSeeds.SameInvariantWithFewerQueries SymbolicDriftGuard.*
       SymbolicUndecided.WhatSpacerAndBmcLeaveUndecidedIsSearchedExplicitlyLast
       SymbolicUndecided.WhatSpacerRefutesGetsItsCounterexampleFromTheExplicitSearch
       SymbolicUndecided.TheExplicitSearchBeforeSpacerFindsWhatAShortBmcMisses)
# symbolic_seeds_test.cpp tests the seeds' packed table, internal to the checker.
target_include_directories(symbolic_test PRIVATE ${PROJECT_SOURCE_DIR}/checker/src)
morphcheck_add_test(symbolic_cli_test
  SOURCES symbolic_cli_test.cpp ../cli/run_command.cpp
  LIBS nlohmann_json::nlohmann_json fmt::fmt
  LABELS cli z3
  SLOW CombinedCli.Organism2WithFourCompetitorsAndIrLossIsDecided SymbolicCli.TheExplicitSearchIsReported
       SymbolicCli.SeedStatesSetTheSeedsOfTheAllKProof)
target_include_directories(symbolic_cli_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../cli)
# --free-robots any: the capped model and its concrete re-check.
morphcheck_add_test(any_k_test
  SOURCES any_k_test.cpp
  LIBS morphcheck::checker morphcheck::organisms morphcheck::properties
  LABELS checker)

# The visited set (compact and plain layouts) against an oracle.
morphcheck_add_test(state_store_test
  SOURCES state_store_test.cpp
  LIBS morphcheck::checker morphcheck::organisms
  LABELS checker
  SLOW StateStore.SearchGivesTheSameCountsWithEitherLayoutAndAnyThreads
       StateStore.ProtocolInstanceOfSeventyBitsSameInEveryLayout)
target_include_directories(state_store_test PRIVATE ${PROJECT_SOURCE_DIR}/checker/src)

# The partial-order reduction against the full search (docs/checker.md, "Partial-order reduction").
morphcheck_add_test(partial_order_test
  SOURCES partial_order_test.cpp
  LIBS morphcheck::checker morphcheck::reports morphcheck::organisms
  LABELS checker
  SLOW PartialOrder.SameVerdictsAsTheFullSearchOnEveryPinnedInstance PartialOrder.SameVerdictsOnTheOrganisms)

# The mirror symmetry reduction against the full search (docs/checker.md, "Mirror symmetry reduction").
morphcheck_add_test(symmetry_reduction_test
  SOURCES symmetry_reduction_test.cpp
  LIBS morphcheck::checker morphcheck::reports morphcheck::organisms
  LABELS checker
  SLOW SymmetryReduction.MirrorIsAnAutomorphismAndBurnsideCountsTheOrbits)
