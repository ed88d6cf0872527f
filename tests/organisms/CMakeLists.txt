morphcheck_add_test(organisms_test
  SOURCES
    paper_values_test.cpp
    sequence_errors_test.cpp
    enumerate_test.cpp
    geometry_test.cpp
    shape_file_test.cpp
    shape_library_test.cpp
    drawing_test.cpp
    mirror_test.cpp
  LIBS morphcheck::organisms
  LABELS organisms)

# Assembly orders: Z3 synthesis against the pre-analysis, order files.
morphcheck_add_test(assembly_order_test
  SOURCES assembly_order_test.cpp
  LIBS morphcheck::organisms
  LABELS organisms
  SLOW AssemblyOrder.SynthesisAgreesWithThePreAnalysisUpToSevenRobots)
