i2a_module(assets DEPS i2a_core)
