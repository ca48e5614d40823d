// Random obstacle mesh cases and their text.
#include "MeshCase.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace cloth
{
namespace fuzz
{

namespace
{

double uniform(std::mt19937_64& rng, double low, double high)
{
  return std::uniform_real_distribution<double>(low, high)(rng);
}

int pick(std::mt19937_64& rng, int count)
{
  return std::uniform_int_distribution<int>(0, count - 1)(rng);
}

MeshCommand queryCommand(const Vec3& point, double reach)
{
  return { MeshCommand::Kind::Query, point, reach, 0.0, {} };
}

MeshCommand moveCommand(double time)
{
  return { MeshCommand::Kind::MoveTo, Vec3{}, time, 0.0, {} };
}

bool chance(std::mt19937_64& rng, double p)
{
  return uniform(rng, 0.0, 1.0) < p;
}

/// A coordinate or a length at the edges of double.
double extreme(std::mt19937_64& rng)
{
  static const double values[] = { std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
    -std::numeric_limits<double>::infinity(), 1e308, -1e308, 1e154, 1e-308, 4.9e-324, -0.0, 0.0, 1e30 };
  return values[pick(rng, static_cast<int>(sizeof values / sizeof values[0]))];
}

void addSoup(MeshCase& c, std::mt19937_64& rng)
{
  const int n = 1 + pick(rng, pick(rng, 10) == 0 ? 2000 : 60);
  for (int k = 0; k < n; ++k)
  {
    c.vertices.push_back({ uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1) });
  }
  const int triangles = pick(rng, 2 * n + 2);
  for (int k = 0; k < triangles; ++k)
  {
    c.triangles.push_back({ pick(rng, n), pick(rng, n), pick(rng, n) });
  }
}

/// An open n x n patch in the z = 0 plane, two triangles a cell.
void addGrid(MeshCase& c, std::mt19937_64& rng)
{
  const int n = 2 + pick(rng, pick(rng, 10) == 0 ? 60 : 10);
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      c.vertices.push_back({ j / (n - 1.0), i / (n - 1.0), 0.0 });
    }
  }
  for (int i = 0; i + 1 < n; ++i)
  {
    for (int j = 0; j + 1 < n; ++j)
    {
      const int a = i * n + j;
      c.triangles.push_back({ a, a + 1, a + n + 1 });
      c.triangles.push_back({ a, a + n + 1, a + n });
    }
  }
}

/// A closed octahedron (signed distances).
void addOctahedron(MeshCase& c)
{
  c.vertices = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 }, { 0, 0, -1 } };
  c.triangles = { { 0, 2, 4 }, { 2, 1, 4 }, { 1, 3, 4 }, { 3, 0, 4 }, { 2, 0, 5 }, { 1, 2, 5 }, { 3, 1, 5 },
    { 0, 3, 5 } };
}

/// Moves the mesh to a random scale (1e-12 to 1e12 m, now and then 1e150)
/// and place, then spoils a few of its numbers.
void distort(MeshCase& c, std::mt19937_64& rng)
{
  const double scale = std::pow(10.0, chance(rng, 0.05) ? 150.0 : uniform(rng, -12, 12));
  const Vec3 offset{ uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1) };
  const double offsetScale = std::pow(10.0, uniform(rng, -12, chance(rng, 0.05) ? 200 : 12));
  for (Vec3& v : c.vertices)
  {
    v = scale * v + offsetScale * offset;
  }
  const int n = static_cast<int>(c.vertices.size());
  if (chance(rng, 0.15))
  {
    double* coordinates[] = { &c.vertices[pick(rng, n)].x, &c.vertices[pick(rng, n)].y, &c.vertices[pick(rng, n)].z };
    *coordinates[pick(rng, 3)] = extreme(rng);
  }
  if (chance(rng, 0.15))
  {
    c.vertices[pick(rng, n)] = c.vertices[pick(rng, n)]; // a repeated vertex: zero-area triangles
  }
  if (!c.triangles.empty() && chance(rng, 0.15))
  {
    static const int indices[] = { -1, n, n + 1, std::numeric_limits<int>::max(), std::numeric_limits<int>::min() };
    c.triangles[pick(rng, static_cast<int>(c.triangles.size()))][pick(rng, 3)] = indices[pick(rng, 5)];
  }
  if (!c.triangles.empty() && chance(rng, 0.15))
  {
    auto& t = c.triangles[pick(rng, static_cast<int>(c.triangles.size()))];
    t[1] = t[0]; // a triangle through one vertex twice
  }
  if (chance(rng, 0.05))
  {
    c.triangles.clear();
  }
}

/// A point near a random vertex (or on it), far away, or extreme.
Vec3 queryPoint(const MeshCase& c, std::mt19937_64& rng, double size)
{
  const Vec3& v = c.vertices[pick(rng, static_cast<int>(c.vertices.size()))];
  switch (pick(rng, 6))
  {
    case 0:
      return v;
    case 1:
    case 2:
    case 3:
    {
      const double d = size * std::pow(10.0, uniform(rng, -6, 1));
      return v + Vec3{ uniform(rng, -d, d), uniform(rng, -d, d), uniform(rng, -d, d) };
    }
    case 4:
      return Vec3{ uniform(rng, -1e6, 1e6), uniform(rng, -1e6, 1e6), uniform(rng, -1e6, 1e6) };
    default:
      return Vec3{ v.x, extreme(rng), v.z };
  }
}

double reach(std::mt19937_64& rng, double size)
{
  return chance(rng, 0.1) ? extreme(rng) : size * std::pow(10.0, uniform(rng, -6, 1));
}

/// Queries, now and then a motion (its end the vertices moved, spoilt now and
/// then) and moves along it with queries.
void addCommands(MeshCase& c, std::mt19937_64& rng)
{
  const Vec3 first = c.vertices.front();
  double size = 0.0;
  for (const Vec3& v : c.vertices)
  {
    size = std::max(size, norm(v - first));
  }
  size = std::isfinite(size) && size > 0.0 ? size : 1.0;
  auto addQueries = [&](int count) {
    for (int k = 0; k < count; ++k)
    {
      c.commands.push_back(queryCommand(queryPoint(c, rng, size), reach(rng, size)));
    }
  };
  addQueries(1 + pick(rng, 30));
  if (!chance(rng, 0.3))
  {
    return;
  }
  MeshCommand motion{ MeshCommand::Kind::Motion, Vec3{}, uniform(rng, -1, 1), 0.0, {} };
  motion.b = chance(rng, 0.1) ? (chance(rng, 0.5) ? motion.a : extreme(rng)) : motion.a + uniform(rng, 1e-9, 2);
  const Vec3 shift{ uniform(rng, -size, size), uniform(rng, -size, size), uniform(rng, -size, size) };
  for (const Vec3& v : c.vertices)
  {
    motion.end.push_back(v + shift + Vec3{ uniform(rng, -0.1, 0.1) * size, 0.0, 0.0 });
  }
  if (chance(rng, 0.1))
  {
    motion.end.pop_back();
  }
  if (!motion.end.empty() && chance(rng, 0.1))
  {
    motion.end[pick(rng, static_cast<int>(motion.end.size()))].y = extreme(rng);
  }
  c.commands.push_back(motion);
  for (int k = 0; k < 1 + pick(rng, 4); ++k)
  {
    const double time = chance(rng, 0.1) ? extreme(rng) : uniform(rng, -2, 4);
    c.commands.push_back(moveCommand(time));
    addQueries(1 + pick(rng, 8));
  }
}

std::string number(double value)
{
  char text[64];
  std::snprintf(text, sizeof text, "%a", value);
  return text;
}

std::string vectorText(const Vec3& v)
{
  return number(v.x) + " " + number(v.y) + " " + number(v.z);
}

double readNumber(std::istringstream& in)
{
  std::string word;
  in >> word;
  return std::strtod(word.c_str(), nullptr);
}

Vec3 readVector(std::istringstream& in)
{
  const double x = readNumber(in), y = readNumber(in);
  return { x, y, readNumber(in) };
}

} // namespace

MeshCase randomMeshCase(std::mt19937_64& rng)
{
  MeshCase c;
  switch (pick(rng, 3))
  {
    case 0: addSoup(c, rng); break;
    case 1: addGrid(c, rng); break;
    default: addOctahedron(c);
  }
  distort(c, rng);
  addCommands(c, rng);
  return c;
}

std::string toText(const MeshCase& c)
{
  std::string text;
  for (const Vec3& v : c.vertices)
  {
    text += "v " + vectorText(v) + "\n";
  }
  for (const auto& t : c.triangles)
  {
    text += "t " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
  }
  for (const MeshCommand& command : c.commands)
  {
    switch (command.kind)
    {
      case MeshCommand::Kind::Query:
        text += "q " + vectorText(command.point) + " " + number(command.a) + "\n";
        break;
      case MeshCommand::Kind::Motion:
        for (const Vec3& v : command.end)
        {
          text += "e " + vectorText(v) + "\n";
        }
        text += "motion " + number(command.a) + " " + number(command.b) + "\n";
        break;
      case MeshCommand::Kind::MoveTo:
        text += "at " + number(command.a) + "\n";
    }
  }
  return text;
}

MeshCase fromText(const std::string& text)
{
  MeshCase c;
  std::istringstream lines(text);
  std::vector<Vec3> end;
  for (std::string line; std::getline(lines, line);)
  {
    std::istringstream in(line);
    std::string kind;
    in >> kind;
    if (kind == "v")
    {
      c.vertices.push_back(readVector(in));
    }
    else if (kind == "t")
    {
      std::array<int, 3> t{};
      in >> t[0] >> t[1] >> t[2];
      c.triangles.push_back(t);
    }
    else if (kind == "q")
    {
      const Vec3 p = readVector(in);
      c.commands.push_back(queryCommand(p, readNumber(in)));
    }
    else if (kind == "e")
    {
      end.push_back(readVector(in));
    }
    else if (kind == "motion")
    {
      const double t0 = readNumber(in);
      c.commands.push_back({ MeshCommand::Kind::Motion, Vec3{}, t0, readNumber(in), std::move(end) });
      end.clear();
    }
    else if (kind == "at")
    {
      c.commands.push_back(moveCommand(readNumber(in)));
    }
    else
    {
      throw std::runtime_error("unknown mesh case line '" + line + "'");
    }
  }
  return c;
}

} // namespace fuzz
} // namespace cloth
