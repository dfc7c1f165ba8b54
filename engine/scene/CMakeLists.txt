# Scene sources: the TriangleMesh every tracer consumes, the glTF loader (the only user of tinygltf) and the
# project's procedural scenes.
add_library(dacrt_scene STATIC
  triangle_mesh.cpp
  camera_pose.cpp
  mesh_builders.cpp
  gltf_accessor_reader.cpp
  gltf_scene_graph.cpp
  gltf_mesh_instancer.cpp
  gltf_geometry_loader.cpp
  hall_scene.cpp
  atrium_scene.cpp
  terrain_scene.cpp
  procedural_scenes.cpp
  scene_source.cpp
)
target_link_libraries(dacrt_scene PUBLIC dacrt::math PRIVATE TinyGLTF::TinyGLTF)
add_library(dacrt::scene ALIAS dacrt_scene)
