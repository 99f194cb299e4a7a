# The shared physics layer: gravity against an independent extended-precision
# model, its tidal differences and gradient.
tb_unit_test(test_physics test_gravity.c)
target_link_libraries(test_physics PRIVATE tb_physics)
