# Core/Distributed: the cloth's rows split across ranks: the row partition,
# the communicator interface the front ends implement, the halo exchange.
cloth_core_part(Distributed
  SOURCES
    HaloExchange.cxx
    RowPartition.cxx
  DEPENDS ClothForces)
