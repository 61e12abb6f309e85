i2a_module(bench DEPS i2a_agent)
