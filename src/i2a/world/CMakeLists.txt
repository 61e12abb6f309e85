i2a_module(world DEPS i2a_assets ${MUJOCO_LIBRARY} ${OSMESA_LIBRARY})
target_include_directories(i2a_world PUBLIC ${MUJOCO_INCLUDE_DIR} PRIVATE ${OSMESA_INCLUDE_DIR})
