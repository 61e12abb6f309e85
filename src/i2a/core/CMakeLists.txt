i2a_module(core DEPS ${OpenCV_LIBS} PNG::PNG nlohmann_json::nlohmann_json Threads::Threads
           PkgConfig::HTTPLIB)
target_include_directories(i2a_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
