# Core/Checkpoint: a run's whole state in one file, and the resume from it.
cloth_core_part(Checkpoint
  SOURCES
    Checkpoint.cxx
  DEPENDS ClothIntegration)
# The program line a checkpoint records and checks on resume.
target_compile_definitions(ClothCheckpoint PRIVATE "CLOTH_VERSION=\"${PROJECT_VERSION}\"")
