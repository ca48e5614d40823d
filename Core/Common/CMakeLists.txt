# Core/Common: vectors, the thread pool, text parsing: what every folder uses.
cloth_core_part(Common
  SOURCES
    BinaryArchive.cxx
    MemoryBudget.cxx
    Parallel.cxx
  DEPENDS Eigen3::Eigen Threads::Threads)
