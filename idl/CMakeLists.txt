# The DDS topic types, compiled once into one static library (idlc_generate alone gives an
# INTERFACE library that recompiles the generated C in every consumer; docs/design.md 3).
idlc_generate(TARGET vg_idl_generated FILES ${CMAKE_CURRENT_SOURCE_DIR}/vg_topics.idl)
get_target_property(_vg_idl_sources vg_idl_generated INTERFACE_SOURCES)
get_target_property(_vg_idl_includes vg_idl_generated INTERFACE_INCLUDE_DIRECTORIES)
add_library(vg_idl STATIC ${_vg_idl_sources})
target_include_directories(vg_idl SYSTEM PUBLIC ${_vg_idl_includes})
target_link_libraries(vg_idl PUBLIC CycloneDDS::ddsc)
set_target_properties(vg_idl PROPERTIES POSITION_INDEPENDENT_CODE ON LINKER_LANGUAGE C)
