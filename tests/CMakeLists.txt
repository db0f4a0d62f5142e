# Tests mirror the source tree: one folder per pipeline stage, and one for the tree's own rules.
foreach(stage config granulation dem cfd_coupling openfoam_case app validation fuzz structure)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt")
    add_subdirectory(${stage})
  endif()
endforeach()
