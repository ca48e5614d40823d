// The vtkClothSimulation's "Obstacles" output: the scene's own obstacles (the
// sphere, the round table, the Cusick support disc, the trays) as surfaces to
// see the cloth rest on. Not wrapped: it speaks in Core types.
#ifndef vtkClothObstacleOutput_h
#define vtkClothObstacleOutput_h

#include "Obstacle.h"

class vtkPolyData;

namespace cloth
{

/// The analytic obstacles as closed triangle surfaces where they are now (a
/// plane has no extent to draw; a mesh obstacle came from the Obstacles input,
/// which is shown by itself). The point array ObstacleIndex says which
/// obstacle of the set a point belongs to.
void fillObstacleOutput(const ObstacleSet& obstacles, vtkPolyData* output);

} // namespace cloth

#endif
