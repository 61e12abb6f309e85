# WordNet's C library (Debian's wordnet-dev) and its dictionary (wordnet-base) give the
# instruction reader its base forms and synonyms
find_library(WORDNET_LIBRARY NAMES wordnet REQUIRED)
find_path(WORDNET_INCLUDE_DIR wn.h REQUIRED)
i2a_module(llm DEPS i2a_api PkgConfig::HTTPLIB OpenSSL::Crypto ${WORDNET_LIBRARY})
target_include_directories(i2a_llm PRIVATE ${WORDNET_INCLUDE_DIR})

# one file per task family (families/*.cc), and its program templates (families/*.py) embedded
# in the library as text
file(GLOB family_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/families/*.cc)
file(GLOB family_templates CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/families/*.py)
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/embedded_templates.cc)
add_custom_command(
  OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${embedded} "-DINPUTS=${family_templates}"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_templates.cmake
  DEPENDS ${family_templates} ${PROJECT_SOURCE_DIR}/cmake/embed_templates.cmake
  COMMENT "Embedding the program templates of llm/families"
  VERBATIM)
target_sources(i2a_llm PRIVATE ${family_sources} ${embedded})
