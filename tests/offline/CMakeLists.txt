# Offline tools (key reduction), on hand-made tracks and on the clips of assets/.
sinew_add_test(key_reduction_test SOURCES key_reduction_test.cpp LIBS sinew::offline sinew::import)
# Motion matching: features and schema on hand-made clips (closed-form values), and databases of the
# O3DE clips in assets/ (box search against brute force on recorded queries, the file's checks).
sinew_add_test(motion_features_test SOURCES motion_features_test.cpp LIBS sinew::offline sinew::import)
sinew_add_test(motion_database_test SOURCES motion_database_test.cpp LIBS sinew::offline sinew::import)
# The motion-matching controller on the O3DE clips (counts operator new: its own binary).
sinew_add_test(motion_matcher_test SOURCES motion_matcher_test.cpp LIBS sinew::offline sinew::import)
# Retargeting: the humanoid auto map and profiles on the assets' rigs, and the per-pose retarget
# against ground truth by construction (a scaled copy of the PAB biped).
sinew_add_test(retarget_test SOURCES humanoid_map_test.cpp retarget_ground_truth_test.cpp retarget_cross_rig_test.cpp LIBS sinew::offline sinew::import)
# A retargeted pose allocates nothing after set-up. Replaces global operator new: its own binary.
sinew_add_test(retarget_alloc_test SOURCES retarget_alloc_test.cpp LIBS sinew::offline sinew::import)
