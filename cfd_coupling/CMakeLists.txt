# cfd_coupling: the OpenFOAM side. OpenFOAM-linked translation units are slow
# to compile, so each is compiled once, in exactly one target:
#   sinterbedFoam  (libsinterbedFoam.so) drag laws, gas, bed fields, reports;
#                  loadable by any OpenFOAM solver through `libs (sinterbedFoam)`
#   packedBedFoam  the volume-averaged pot-grate solver
add_library(sinterbed_cfd_core INTERFACE)
target_include_directories(sinterbed_cfd_core INTERFACE
  "${CMAKE_CURRENT_SOURCE_DIR}/include")

# Reading DEM beds and writing particle forces (plain C++, HDF5 through the DEM's wrapper).
add_library(sinterbed_particle_bed particles/particle_bed.cpp particles/particle_samples.cpp particles/live_bed.cpp)
target_link_libraries(sinterbed_particle_bed PUBLIC sinterbed_cfd_core PRIVATE sinterbed_dem sinterbed_granulation hdf5::hdf5)

# The coupled bed with its drag as a ParaView file (plain C++, the DEM's VTP writer).
add_library(sinterbed_particle_drag_vtp functionObjects/particleDragVtp.cpp)
target_link_libraries(sinterbed_particle_drag_vtp PUBLIC sinterbed_cfd_core PRIVATE sinterbed_dem)

if(SINTERBED_WITH_OPENFOAM)
  add_library(sinterbedFoam SHARED
    drag/dragModel.C
    drag/Gidaspow.C
    drag/Ergun.C
    drag/BeetstraVanDerHoefKuipers.C
    drag/EisfeldSchnitzlein.C
    gas/gasProperties.C
    bed/bedFields.C
    bed/bedFieldsPrescribed.C
    bed/bedFieldsSources.C
    bed/bedMapping.C
    bed/bedSmoothing.C
    bed/bedPlanes.C
    bed/potBounds.C
    bed/sampleCells.C
    functionObjects/potGrateReport.C
    functionObjects/sinterbedCoupling.C
    functionObjects/couplingOptions.C
    functionObjects/twoWayBed.C
    boundaryConditions/suctionInletVelocityFvPatchVectorField.C
    boundaryConditions/superficialVelocityInletFvPatchVectorField.C)
  target_include_directories(sinterbedFoam PUBLIC
    "${CMAKE_CURRENT_SOURCE_DIR}/drag" "${CMAKE_CURRENT_SOURCE_DIR}/gas"
    "${CMAKE_CURRENT_SOURCE_DIR}/bed" "${CMAKE_CURRENT_SOURCE_DIR}/functionObjects"
    "${CMAKE_CURRENT_SOURCE_DIR}/boundaryConditions")
  target_link_libraries(sinterbedFoam PUBLIC OpenFOAM::OpenFOAM sinterbed_cfd_core PRIVATE sinterbed_particle_bed
                        sinterbed_particle_drag_vtp nlohmann_json::nlohmann_json)

  add_executable(packedBedFoam solver/packedBedFoam.C)
  target_include_directories(packedBedFoam PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/solver")
  target_link_libraries(packedBedFoam PRIVATE sinterbedFoam)
endif()
