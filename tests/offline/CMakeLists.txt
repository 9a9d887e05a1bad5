# Offline tools (key reduction), on hand-made tracks and on the clips of assets/.
sinew_add_test(key_reduction_test SOURCES key_reduction_test.cpp LIBS sinew::offline sinew::import)
# Retargeting: the humanoid auto map and profiles on the assets' rigs, and the per-pose retarget
# against ground truth by construction (a scaled copy of the PAB biped).
sinew_add_test(retarget_test SOURCES humanoid_map_test.cpp retarget_ground_truth_test.cpp retarget_cross_rig_test.cpp LIBS sinew::offline sinew::import)
# A retargeted pose allocates nothing after set-up. Replaces global operator new: its own binary.
sinew_add_test(retarget_alloc_test SOURCES retarget_alloc_test.cpp LIBS sinew::offline sinew::import)
