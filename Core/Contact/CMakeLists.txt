# Core/Contact: obstacles, their contact response and barrier, self-collision.
cloth_core_part(Contact
  SOURCES
    BoxHash.cxx
    ClosestPoints.cxx
    LayerCrossing.cxx
    Obstacle.cxx
    ObstacleBarrier.cxx
    ObstacleContact.cxx
    SelfCollision.cxx
    SelfCollisionSearch.cxx
    TriangleMeshObstacle.cxx
  DEPENDS ClothParameters)
