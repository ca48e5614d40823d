# Core/State: the grid, the particles' state, the 13-point stencil, the spatial hash.
cloth_core_part(State
  SOURCES
    ClothGrid.cxx
    ClothState.cxx
  DEPENDS ClothCommon)
