sinew_add_test(editor_test
  SOURCES canonical_json_test.cpp document_test.cpp every_kind_test.cpp validation_test.cpp
          random_operations_test.cpp large_graph_test.cpp positions_test.cpp
  LIBS sinew::editor)
