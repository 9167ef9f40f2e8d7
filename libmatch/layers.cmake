# The library's layers, lowest first, and the module folders of each. A module may include headers
# of its own layer and of lower layers only (the test `layering` scans every #include, and the
# layer libraries link only downwards). Read by libmatch/CMakeLists.txt and tests/check_layers.cmake.
set(LIBMATCH_LAYERS core eval init driver)
# Meshes, the shell energy and its solver, the exact projection.
set(LIBMATCH_LAYER_core util mesh projection energy)
# Measuring and showing maps: error statistics, geodesics, distortion, images and panels.
set(LIBMATCH_LAYER_eval eval visual)
# Initial maps: landmarks, spectral and orbifold maps, rigid alignment.
set(LIBMATCH_LAYER_init init)
# Running matches: configuration (YAML), pipeline, batch, checkpoints, multiscale, shell space,
# transfer and synthetic pairs.
set(LIBMATCH_LAYER_driver driver multiscale shell_space synthetic transfer)
