# WordNet's C library (Debian's wordnet-dev) and its dictionary (wordnet-base) give the
# instruction reader its base forms and synonyms
find_library(WORDNET_LIBRARY NAMES wordnet REQUIRED)
find_path(WORDNET_INCLUDE_DIR wn.h REQUIRED)
i2a_module(llm DEPS i2a_api PkgConfig::HTTPLIB OpenSSL::Crypto ${WORDNET_LIBRARY})
target_include_directories(i2a_llm PRIVATE ${WORDNET_INCLUDE_DIR})
