i2a_module(script DEPS i2a_core)
