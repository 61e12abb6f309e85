i2a_module(bench DEPS i2a_agent i2a_perception)
