# Offline tools (key reduction), on hand-made tracks and on the clips of assets/.
sinew_add_test(key_reduction_test SOURCES key_reduction_test.cpp LIBS sinew::offline sinew::import)
# Motion matching: features and schema on hand-made clips (closed-form values), and databases of the
# O3DE clips in assets/ (box search against brute force on recorded queries, the file's checks).
sinew_add_test(motion_features_test SOURCES motion_features_test.cpp LIBS sinew::offline sinew::import)
sinew_add_test(motion_database_test SOURCES motion_database_test.cpp LIBS sinew::offline sinew::import)
# The motion-matching controller on the O3DE clips (counts operator new: its own binary).
sinew_add_test(motion_matcher_test SOURCES motion_matcher_test.cpp LIBS sinew::offline sinew::import)
