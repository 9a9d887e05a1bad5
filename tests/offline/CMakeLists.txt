# Offline tools (key reduction), on hand-made tracks and on the clips of assets/.
sinew_add_test(key_reduction_test SOURCES key_reduction_test.cpp LIBS sinew::offline sinew::import)
