# Vocabulary and maths shared by every layer, with no GL, window or image
# library: Result and Error, the decoded Image, the probe mappings.
add_library(ps_base STATIC mesh_kind.cpp probe_mapping.cpp texture_sampling.cpp)
ps_layer(ps_base base)
target_link_libraries(ps_base PUBLIC glm::glm)
