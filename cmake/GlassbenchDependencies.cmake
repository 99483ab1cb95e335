# Every third-party package glassbench uses, all from Debian (scripts/install-deps.sh).
find_package(OpenImageIO REQUIRED)
# Debian bug: the imported OIIO target lists /usr/include/opencv4, which does not exist.
get_target_property(_oiio_inc OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
list(FILTER _oiio_inc EXCLUDE REGEX "opencv4")
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_oiio_inc}")

# OpenEXR and libpng (both already OIIO's dependencies) read EXR and PNG files without OIIO.
find_package(OpenEXR REQUIRED)
find_package(PNG REQUIRED)
find_package(glm REQUIRED)
find_package(TBB REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 QUIET CONFIG)
if(NOT TARGET CLI11::CLI11)
  # Debian's libcli11-dev ships the headers only.
  add_library(CLI11::CLI11 INTERFACE IMPORTED)
endif()
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)  # core checks PNG image data before libpng sees it (png_check.h)
# Mesh files (OBJ, PLY, glTF 2.0) for the scene's mesh objects: one reader for all three
# (docs/scene-format.md, "Mesh files", says why assimp rather than tinyobjloader + tinygltf).
find_package(assimp REQUIRED)
