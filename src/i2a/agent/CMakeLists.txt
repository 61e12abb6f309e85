i2a_module(agent DEPS i2a_tasks i2a_api i2a_llm i2a_speech)
