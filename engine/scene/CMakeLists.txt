# Scene sources: the TriangleMesh every tracer consumes, the glTF loaders (the only users of tinygltf), the
# project's procedural scenes and the render scenes (materials, textures, lights) built on them.
add_library(dacrt_scene STATIC
  triangle_mesh.cpp
  camera_pose.cpp
  mesh_builders.cpp
  vertex_normals.cpp
  gltf_model_file.cpp
  gltf_accessor_reader.cpp
  gltf_scene_graph.cpp
  gltf_animation.cpp
  gltf_skins.cpp
  keyframe_interpolation.cpp
  gltf_mesh_instancer.cpp
  gltf_camera_pose.cpp
  gltf_geometry_loader.cpp
  hall_scene.cpp
  atrium_scene.cpp
  terrain_scene.cpp
  procedural_scenes.cpp
  scene_source.cpp
)
# TBB: skinning and morphing a frame run over the vertices in parallel (gltf_mesh_instancer.cpp).
target_link_libraries(dacrt_scene PUBLIC dacrt::math PRIVATE TinyGLTF::TinyGLTF TBB::tbb)
# Render scenes decode textures through dacrt::image (OpenImageIO).
target_sources(dacrt_scene PRIVATE
  gltf_textures.cpp
  gltf_materials.cpp
  gltf_lights.cpp
  gltf_render_scene_loader.cpp
  animated_gltf_scene.cpp
  gltf_ignored_features.cpp
  builtin_scenes.cpp
)
target_link_libraries(dacrt_scene PUBLIC dacrt::image)
add_library(dacrt::scene ALIAS dacrt_scene)
