i2a_module(api DEPS i2a_script i2a_perception i2a_world)
