i2a_module(tasks DEPS i2a_world)
