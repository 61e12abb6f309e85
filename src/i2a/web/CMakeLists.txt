i2a_module(web DEPS i2a_agent i2a_trace PkgConfig::HTTPLIB OpenSSL::Crypto)
