morphcheck_add_test(model_test
  SOURCES protocol_core_test.cpp
  LIBS morphcheck::model
  LABELS model)
