# One target per layer (DESIGN.md section 2). The arrows of the design are the
# link lines: the agent's targets (vision, memory, executive, agent) never link
# star_games, so the agent cannot read game state.
star_layer(star_core core opencv_core opencv_imgproc opencv_imgcodecs yaml-cpp nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(star_core PRIVATE STAR_DEFAULT_DATA_DIR="${CMAKE_SOURCE_DIR}/data")
star_layer(star_games games star_core)
star_layer(star_screen screen star_core X11::X11 X11::Xext X11::Xtst)
star_layer(star_vision vision star_core opencv_imgproc Eigen3::Eigen ${TORCH_LIBRARIES})
# The per-frame kernels get -O3: GCC 12's -O2 vectorises only loops whose trip
# count it knows, and these inner loops run along image rows.
set_source_files_properties(vision/dense_cnn.cpp vision/foveate.cpp vision/saliency.cpp vision/edges.cpp
                            vision/line_grow.cpp
                            PROPERTIES COMPILE_OPTIONS "-O3")
star_layer(star_memory memory star_core star_vision)
star_layer(star_executive executive star_core star_vision star_memory)
star_layer(star_agent agent star_executive star_memory star_vision star_core)
star_layer(star_run run star_agent star_games star_screen)
star_layer(star_tools tools star_run star_vision SDL2::SDL2)
add_subdirectory(cli)
