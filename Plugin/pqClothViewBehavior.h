// What the ParaView GUI does when a Cloth Simulation is first shown (GUI only;
// pvpython and the state files set these themselves): the cloth is seen in a
// three-quarter view with z up, not edge-on down -z; its colour map grows with
// the data at every time step (at t = 0 Strain is zero everywhere, and a map set
// on Apply would stay at that empty range through Play); the scene's obstacles
// (port 2) are a solid grey; a KES scene's loop (port 1) opens in a Line Chart
// beside the cloth, and wherever shown in a chart it is plotted against its
// deformation column, not the row index. The scenes keep
// z up, as the paper's and the textile standards' layouts do, rather than being
// turned for ParaView's default camera (README, "What you see first").
#pragma once

#include <QObject>

class pqDataRepresentation;
class pqServerManagerModelItem;

class pqClothViewBehavior : public QObject
{
  Q_OBJECT
  typedef QObject Superclass;

public:
  pqClothViewBehavior(QObject* parent = nullptr);
  ~pqClothViewBehavior() override;

  /// pqAutoStartInterface: called when the plugin is loaded, and at exit.
  void startup();
  void shutdown();

private Q_SLOTS:
  void itemAdded(pqServerManagerModelItem* item);

private:
  /// Once ParaView has finished showing the representation (its colour map,
  /// its own camera reset).
  void setUp(pqDataRepresentation* representation);
};
