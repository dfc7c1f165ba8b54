# The service schema: C++ messages (protoc) and the gRPC service stubs (grpc_cpp_plugin), generated into the
# build folder and included as "dacrt/v1/render.pb.h" / "dacrt/v1/render.grpc.pb.h".
add_library(dacrt_proto STATIC dacrt/v1/render.proto)
set(DACRT_PROTO_OUT ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${DACRT_PROTO_OUT})
protobuf_generate(TARGET dacrt_proto LANGUAGE cpp
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR} PROTOC_OUT_DIR ${DACRT_PROTO_OUT})
protobuf_generate(TARGET dacrt_proto LANGUAGE grpc
  GENERATE_EXTENSIONS .grpc.pb.h .grpc.pb.cc
  PLUGIN "protoc-gen-grpc=$<TARGET_FILE:gRPC::grpc_cpp_plugin>"
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR} PROTOC_OUT_DIR ${DACRT_PROTO_OUT})
target_include_directories(dacrt_proto PUBLIC ${DACRT_PROTO_OUT})
target_link_libraries(dacrt_proto PUBLIC protobuf::libprotobuf gRPC::grpc++)
# Generated code is not ours to warn about.
target_compile_options(dacrt_proto PRIVATE -w)
add_library(dacrt::proto ALIAS dacrt_proto)
