# The Promela export (promela/): SPIN's full search on the exported model
# finds check's verdicts and state counts; SPIN trails read back replay.
morphcheck_add_test(promela_test
  SOURCES spin_equality_test.cpp trail_roundtrip_test.cpp export_cli_test.cpp rules_equality_test.cpp spin_runner.cpp
  LIBS morphcheck::promela morphcheck::checker morphcheck::reports morphcheck::organisms
  LABELS promela
  # Every test that compiles and runs SPIN's pan.
  SLOW *SpinEquality.* *RulesEquality.* SpinTrail.DeadlockTrailReplaysAsAVerifiedTrace
       SpinTrail.AssertionTrailReplaysAsAVerifiedTrace RulesTrail.DeadlockTrailReplaysAsAVerifiedTrace
       RulesTrail.AssertionTrailReplaysAsAVerifiedTrace RulesExport.ADroppedRuleChangesSpinsCount
       SpinExport.ADroppedCommandChangesSpinsCount ExportCli.APathCannotEndTheHeaderCommentAndBecomeCode)
target_include_directories(promela_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../checker)
