i2a_module(llm DEPS i2a_api PkgConfig::HTTPLIB OpenSSL::Crypto)
