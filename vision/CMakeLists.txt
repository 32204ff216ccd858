# The vision service (docs/vision.md).
#
# pbs::vision_api: the plain types and the CameraProvider interface (no gRPC), always built;
# the simulator's cameras implement it.
# pbs::vision: the generated protobuf/gRPC code, the server, the client and the PNG/JPEG codec.
# Optional: built when gRPC, protobuf, libpng and libjpeg are found (Debian: libgrpc++-dev
# protobuf-compiler-grpc libprotobuf-dev protobuf-compiler libpng-dev libjpeg-dev). Without it
# PBS builds and runs, and whatever would use it says why it cannot (PBS_VISION_MISSING).
# gRPC stays PRIVATE: no public header of pbs::vision includes a generated or a gRPC header.
add_library(pbs_vision_api STATIC src/camera.cpp)
add_library(pbs::vision_api ALIAS pbs_vision_api)
target_include_directories(pbs_vision_api PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pbs_vision_api PUBLIC pbs::core)

option(PBS_WITH_VISION "Build the vision service (gRPC) when its packages are found" ON)
set(PBS_VISION_MISSING "")
if(PBS_WITH_VISION)
  find_package(Protobuf QUIET)
  find_package(gRPC CONFIG QUIET)
  find_package(PNG QUIET)
  find_package(JPEG QUIET)
  find_program(PBS_GRPC_CPP_PLUGIN grpc_cpp_plugin)
  if(NOT Protobuf_FOUND OR NOT Protobuf_PROTOC_EXECUTABLE)
    list(APPEND PBS_VISION_MISSING "protobuf (libprotobuf-dev, protobuf-compiler)")
  endif()
  if(NOT gRPC_FOUND OR NOT PBS_GRPC_CPP_PLUGIN)
    list(APPEND PBS_VISION_MISSING "gRPC (libgrpc++-dev, protobuf-compiler-grpc)")
  endif()
  if(NOT PNG_FOUND)
    list(APPEND PBS_VISION_MISSING "libpng (libpng-dev)")
  endif()
  if(NOT JPEG_FOUND)
    list(APPEND PBS_VISION_MISSING "libjpeg (libjpeg-dev)")
  endif()
else()
  set(PBS_VISION_MISSING "PBS_WITH_VISION=OFF")
endif()
list(JOIN PBS_VISION_MISSING ", " PBS_VISION_MISSING)
set(PBS_VISION_MISSING "${PBS_VISION_MISSING}" PARENT_SCOPE)

if(NOT PBS_VISION_MISSING STREQUAL "")
  message(STATUS "Vision service (gRPC): off, missing ${PBS_VISION_MISSING}")
  return()
endif()
message(STATUS "Vision service (gRPC): on (gRPC ${gRPC_VERSION}, protobuf ${Protobuf_VERSION})")

set(proto ${CMAKE_CURRENT_SOURCE_DIR}/proto/pbs/vision/v1/vision.proto)
set(gen ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(gen_files
  ${gen}/pbs/vision/v1/vision.pb.h ${gen}/pbs/vision/v1/vision.pb.cc
  ${gen}/pbs/vision/v1/vision.grpc.pb.h ${gen}/pbs/vision/v1/vision.grpc.pb.cc)
add_custom_command(
  OUTPUT ${gen_files}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen}
  COMMAND ${Protobuf_PROTOC_EXECUTABLE} --proto_path=${CMAKE_CURRENT_SOURCE_DIR}/proto
    --cpp_out=${gen} --grpc_out=${gen} --plugin=protoc-gen-grpc=${PBS_GRPC_CPP_PLUGIN} ${proto}
  DEPENDS ${proto}
  COMMENT "protoc: vision.proto"
  VERBATIM)

# The generated code is not ours to keep warning-free.
add_library(pbs_vision_proto OBJECT ${gen_files})
target_include_directories(pbs_vision_proto SYSTEM PUBLIC ${gen})
target_link_libraries(pbs_vision_proto PUBLIC protobuf::libprotobuf gRPC::grpc++)
target_compile_options(pbs_vision_proto PRIVATE -w)

add_library(pbs_vision STATIC
  src/image_codec.cpp
  src/proto_convert.cpp
  src/server.cpp
  src/client.cpp)
add_library(pbs::vision ALIAS pbs_vision)
target_include_directories(pbs_vision PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(pbs_vision SYSTEM PRIVATE ${gen})
target_link_libraries(pbs_vision PUBLIC pbs::vision_api
  PRIVATE pbs_vision_proto protobuf::libprotobuf gRPC::grpc++ PNG::PNG JPEG::JPEG)
# Whoever links pbs::vision may use it (the tab, `pbs vision`, `pbs sim`).
target_compile_definitions(pbs_vision PUBLIC PBS_HAVE_VISION=1)
