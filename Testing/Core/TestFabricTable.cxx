// The measured fabric tables (FabricTable.h) and the validation's statistics
// (DrapeValidation.h): the shipped table read and converted against hand
// values, malformed tables rejected with file:line, and Spearman's rank
// correlation against hand-computed values.
#include "DrapeValidation.h"
#include "FabricTable.h"

#include "TestUtilities.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

using namespace cloth;

namespace
{
std::string errorOf(const std::string& path)
{
  try
  {
    readFabricTable(path);
  }
  catch (const std::invalid_argument& e)
  {
    return e.what();
  }
  return "(accepted)";
}

const std::string Header = "# source: a test\nfabric,W [g/m^2],B_warp [uN*m],B_weft [uN*m],G [N/m],DC [%]\n";
} // namespace

TEST(FabricTable, TheShippedTableReadsInSIAsPrinted)
{
  const FabricTable table = readFabricTable(CLOTH_DATA_DIR "/validation/buyukaslan-2018.csv");
  ASSERT_EQ(table.fabrics.size(), 14u);
  EXPECT_NE(table.source.find("Büyükaslan"), std::string::npos);
  // Table 3.1, first row: Fabric 2, 111 g/m^2, DC 0.344, G 43.195 N/m, B 1.069 and 0.584 uN m.
  const MeasuredFabric& f = table.fabrics[0];
  EXPECT_EQ(f.material.name, "Fabric 2");
  EXPECT_DOUBLE_EQ(f.material.arealDensity, 0.111);
  EXPECT_DOUBLE_EQ(f.material.bendingRigidityWarp, 1.069e-6);
  EXPECT_DOUBLE_EQ(f.material.bendingRigidityWeft, 0.584e-6);
  EXPECT_DOUBLE_EQ(f.material.shearRigidityWarp, 43.195);
  EXPECT_DOUBLE_EQ(f.material.shearRigidityWeft, 43.195);
  EXPECT_EQ(f.material.bendingHysteresisWarp, 0.0);
  EXPECT_DOUBLE_EQ(f.drapeCoefficient, 0.344);
  EXPECT_EQ(f.nodes, -1);
  EXPECT_DOUBLE_EQ(f.specimenDiameter, 0.36);
  EXPECT_DOUBLE_EQ(f.supportDiameter, 0.18);
  EXPECT_EQ(table.fabrics[13].material.name, "Fabric 15");
  EXPECT_DOUBLE_EQ(table.fabrics[13].material.bendingRigidityWeft, 7.589e-6);
}

TEST(FabricTable, ThePetrakTableReadsItsFastColumnsInSI)
{
  const FabricTable table = readFabricTable(CLOTH_DATA_DIR "/validation/petrak-2021.csv");
  ASSERT_EQ(table.fabrics.size(), 9u);
  EXPECT_NE(table.source.find("Petrak"), std::string::npos);
  // F2: 83.7 g/m^2, FAST B 2.1 (warp) and 1.1 (weft) uN m, G 16 N/m, Kd 0.227,
  // on the 30 / 18 cm drapemeter; the KES columns are not read.
  const MeasuredFabric& f = table.fabrics[1];
  EXPECT_EQ(f.material.name, "F2");
  EXPECT_DOUBLE_EQ(f.material.arealDensity, 0.0837);
  EXPECT_DOUBLE_EQ(f.material.bendingRigidityWarp, 2.1e-6);
  EXPECT_DOUBLE_EQ(f.material.bendingRigidityWeft, 1.1e-6);
  EXPECT_DOUBLE_EQ(f.material.shearRigidityWarp, 16.0);
  EXPECT_DOUBLE_EQ(f.drapeCoefficient, 0.227);
  EXPECT_DOUBLE_EQ(f.specimenDiameter, 0.30);
  EXPECT_DOUBLE_EQ(f.supportDiameter, 0.18);
  EXPECT_EQ(table.fabrics[8].material.name, "F9");
  EXPECT_DOUBLE_EQ(table.fabrics[8].material.bendingRigidityWarp, 94.3e-6);
}

TEST(FabricTable, KesUnitsAndPercentConvert)
{
  const std::string path = fixtures::writeTempFile("kes.csv",
    "# source: a test\nfabric,W [mg/cm^2],B_warp [gf*cm^2/cm],B_weft [gf*cm^2/cm],G_warp [gf/cm/deg],"
    "G_weft [gf/cm/deg],2HB_warp [gf*cm/cm],2HB_weft [gf*cm/cm],2HG [gf/cm],DC [%],nodes,specimen [m],support [cm]\n"
    "cotton,20,0.2,0.2,1.5,1.5,0.2,0.2,2,75,6,0.3,18\n");
  const MeasuredFabric f = readFabricTable(path).fabrics[0];
  EXPECT_NEAR(f.material.arealDensity, 0.2, 1e-15);               // 20 mg/cm^2
  EXPECT_NEAR(f.material.bendingRigidityWarp, 1.96133e-5, 1e-18); // 0.2 gf cm^2/cm
  EXPECT_NEAR(f.material.shearRigidityWarp, 1.5 * 0.980665 / (3.14159265358979 / 180.0), 1e-9);
  EXPECT_NEAR(f.drapeCoefficient, 0.75, 1e-15);
  EXPECT_EQ(f.nodes, 6);
  EXPECT_DOUBLE_EQ(f.specimenDiameter, 0.3);
  EXPECT_DOUBLE_EQ(f.supportDiameter, 0.18);

  // Without the drapemeter columns: the standards' 30 / 18 cm, whatever else
  // the row gives (its node count is not a diameter).
  const MeasuredFabric plain = readFabricTable(fixtures::writeTempFile("plain.csv",
    "# source: a test\nfabric,W [g/m^2],B_warp [uN*m],B_weft [uN*m],G [N/m],DC [1],nodes\nA,120,1,1,40,0.5,7\n"))
                                 .fabrics[0];
  EXPECT_EQ(plain.nodes, 7);
  EXPECT_DOUBLE_EQ(plain.specimenDiameter, 0.30);
  EXPECT_DOUBLE_EQ(plain.supportDiameter, 0.18);
}

TEST(FabricTable, MalformedTablesNameTheFileAndLine)
{
  struct Case
  {
    const char* name;
    std::string text;
    std::string expected;
  };
  const Case cases[] = {
    { "nosource.csv", "fabric,DC [1]\nA,0.5\n", "must come before the fabrics" },
    { "badcell.csv", Header + "A,120,x,1,40,50\n", "badcell.csv:3: " },
    { "cells.csv", Header + "A,120,1,1,40\n", "cells.csv:3: expected 6 cells, got 5" },
    { "unit.csv", "# source: a test\nfabric,W [stone],B_warp [uN*m],B_weft [uN*m],G [N/m],DC [%]\nA,1,1,1,1,1\n",
      "unit.csv:3: unit 'stone' is not a unit of W" },
    { "dcunit.csv", "# source: a test\nfabric,DC [mm]\n", "dcunit.csv:2: unit 'mm' is not a unit of DC" },
    { "nodc.csv", "# source: a test\nfabric,W [g/m^2]\n", "nodc.csv:2: missing column 'DC'" },
    { "negative.csv", Header + "A,120,1,1,40,-5\n", "negative.csv:3: DC must be a finite number >= 0" },
    { "nodes.csv", "# source: a test\nfabric,W [g/m^2],B_warp [uN*m],B_weft [uN*m],G [N/m],DC [1],nodes\n"
                   "A,120,1,1,40,0.5,1e308\n",
      "nodes.csv:3: nodes must be at most 2147483647" },
    { "missing.csv", "# source: a test\nfabric,W [g/m^2],DC [%]\nA,120,50\n", "missing.csv:3: missing key 'B_warp'" },
    { "empty.csv", "# source: a test\n" + Header.substr(17), "no fabric rows" },
  };
  for (const Case& c : cases)
  {
    const std::string message = errorOf(fixtures::writeTempFile(c.name, c.text));
    EXPECT_NE(message.find(c.expected), std::string::npos) << c.name << ": " << message;
  }
}

TEST(DrapeValidation, RankCorrelationIsSpearmansWithTiedRanks)
{
  EXPECT_DOUBLE_EQ(rankCorrelation({ 1, 2, 3, 4 }, { 10, 20, 30, 40 }), 1.0);
  EXPECT_DOUBLE_EQ(rankCorrelation({ 1, 2, 3, 4 }, { 4, 3, 2, 1 }), -1.0);
  // Hand values (the Pearson correlation of the ranks): 0.9 and, with a tie,
  // 0.9486832980505139 (scipy.stats.spearmanr gives the same).
  EXPECT_NEAR(rankCorrelation({ 0.3, 0.1, 0.2, 0.5, 0.4 }, { 0.25, 0.2, 0.1, 0.6, 0.35 }), 0.9, 1e-12);
  EXPECT_NEAR(rankCorrelation({ 1, 2, 2, 3 }, { 1, 3, 2, 4 }), 0.9486832980505139, 1e-12);
  EXPECT_TRUE(std::isnan(rankCorrelation({ 1 }, { 2 })));
  EXPECT_TRUE(std::isnan(rankCorrelation({ 1, 1, 1 }, { 1, 2, 3 })));
}

TEST(DrapeValidation, FiguresAreOverEveryFabricAndPerTable)
{
  // Two tables: a (errors 0.1, 0.0, 0.2) and b (errors 0.3, 0.1).
  auto row = [](const char* table, double measured, double simulated) {
    FabricValidation v;
    v.table = table;
    v.measured = measured;
    v.simulated = simulated;
    return v;
  };
  const std::vector<FabricValidation> tableA = { row("a", 0.3, 0.4), row("a", 0.5, 0.5), row("a", 0.7, 0.5) };
  const std::vector<FabricValidation> tableB = { row("b", 0.2, 0.5), row("b", 0.6, 0.7) };
  std::vector<FabricValidation> rows = tableA;
  rows.insert(rows.end(), tableB.begin(), tableB.end());
  const ValidationFigures a = validationFigures(tableA, "a"), b = validationFigures(tableB, "b");
  const ValidationFigures all = validationFigures(rows);
  EXPECT_EQ(a.fabricCount, 3);
  EXPECT_NEAR(a.meanAbsoluteError, 0.1, 1e-15);
  EXPECT_DOUBLE_EQ(a.rankCorrelation, rankCorrelation({ 0.4, 0.5, 0.5 }, { 0.3, 0.5, 0.7 }));
  EXPECT_EQ(b.fabricCount, 2);
  EXPECT_NEAR(b.meanAbsoluteError, 0.2, 1e-15);
  EXPECT_DOUBLE_EQ(b.rankCorrelation, 1.0);
  EXPECT_EQ(all.fabricCount, 5);
  EXPECT_NEAR(all.meanAbsoluteError, 0.14, 1e-15);
  EXPECT_DOUBLE_EQ(all.rankCorrelation, rankCorrelation({ 0.4, 0.5, 0.5, 0.5, 0.7 }, { 0.3, 0.5, 0.7, 0.2, 0.6 }));
  EXPECT_EQ(a.table, "a");
  EXPECT_TRUE(all.table.empty());
  EXPECT_TRUE(std::isnan(validationFigures({}, "c").meanAbsoluteError));
}
