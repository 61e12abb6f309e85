i2a_module(perception DEPS i2a_core i2a_assets)
