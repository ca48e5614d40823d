// Geometric multigrid V-cycle on the particle grid: bilinear transfers,
// Galerkin coarse operators, band-coloured block Gauss-Seidel, dense coarsest
// solve (Multigrid.h).
#include "Multigrid.h"

#include "Parallel.h"

#include <algorithm>

namespace cloth
{

namespace
{

/// Rows per Gauss-Seidel band: at least the stencil's reach (2 rows), so that
/// two bands of the same colour, one band apart, never couple.
constexpr int BandRows = 4;

/// Points along a direction of n after coarsening (n itself when n <= 3).
int coarsened(int n)
{
  return n > 3 ? (n + 2) / 2 : n;
}

} // namespace

void invertDiagonalBlocks(const BlockStencilMatrix& a, std::vector<Block3>& inverse)
{
  const PaddedGrid& g = a.grid();
  inverse.assign(static_cast<std::size_t>(g.nodes()), Block3::Identity());
  const int centre = a.centre();
  parallelFor(0, g.ny, [&](long long i) {
    for (int j = 0; j < g.nx; ++j)
    {
      const long long p = g.index(static_cast<int>(i), j);
      // An SPD 3 x 3 block: the cofactor inverse is exact enough and cheap.
      inverse[static_cast<std::size_t>(p)] = a.block(p, centre).inverse();
    }
  }, gridGrain(g, g.ny));
}

PaddedGrid Multigrid::grid(int level) const
{
  return level == 0 ? FineGrid : Levels[static_cast<std::size_t>(level - 1)].a.grid();
}

void Multigrid::buildStructure(const PaddedGrid& fine, const std::vector<std::uint8_t>& fixed)
{
  FineGrid = fine;
  FixedKey = fixed;
  FineFixed.assign(static_cast<std::size_t>(fine.nodes()), 0);
  for (int i = 0; i < fine.ny; ++i)
  {
    for (int j = 0; j < fine.nx; ++j)
    {
      FineFixed[static_cast<std::size_t>(fine.index(i, j))] = fixed[static_cast<std::size_t>(i) * fine.nx + j];
    }
  }
  FineResidual = paddedZero(fine);

  auto transfer = [](int fineCount, int coarseCount) {
    Transfer t;
    t.parents.assign(static_cast<std::size_t>(fineCount), { { { 0, 0.0 }, { 0, 0.0 } } });
    t.children.assign(static_cast<std::size_t>(coarseCount), {});
    auto position = [&](int coarse) { return coarseCount == fineCount ? coarse : std::min(2 * coarse, fineCount - 1); };
    for (int a = 0; a < fineCount; ++a)
    {
      auto& parents = t.parents[static_cast<std::size_t>(a)];
      const int left = coarseCount == fineCount ? a : a / 2;
      if (position(left) == a)
      {
        parents[0] = { left, 1.0 };
      }
      else if (position(left + 1) == a)
      {
        parents[0] = { left + 1, 1.0 };
      }
      else
      {
        // Linear in the fine index between the two coarse points around a.
        const double span = position(left + 1) - position(left);
        parents[0] = { left, (position(left + 1) - a) / span };
        parents[1] = { left + 1, (a - position(left)) / span };
      }
      for (const auto& link : parents)
      {
        if (link.weight > 0.0)
        {
          t.children[static_cast<std::size_t>(link.index)].push_back({ a, link.weight });
        }
      }
    }
    return t;
  };

  Levels.clear();
  PaddedGrid g = fine;
  const std::vector<std::uint8_t>* finerFixed = &FineFixed;
  while (g.nx * g.ny > MaxCoarsestNodes && (coarsened(g.nx) != g.nx || coarsened(g.ny) != g.ny))
  {
    Level level;
    const PaddedGrid coarse{ coarsened(g.nx), coarsened(g.ny) };
    level.rows = transfer(g.ny, coarse.ny);
    level.columns = transfer(g.nx, coarse.nx);
    level.a.shape(coarse, squareStencil());
    // A coarse node is fixed when every fine node it interpolates to is.
    level.fixed.assign(static_cast<std::size_t>(coarse.nodes()), 0);
    for (int i = 0; i < coarse.ny; ++i)
    {
      for (int j = 0; j < coarse.nx; ++j)
      {
        bool allFixed = true;
        for (const auto& r : level.rows.children[static_cast<std::size_t>(i)])
        {
          for (const auto& c : level.columns.children[static_cast<std::size_t>(j)])
          {
            allFixed = allFixed && (*finerFixed)[static_cast<std::size_t>(g.index(r.index, c.index))];
          }
        }
        level.fixed[static_cast<std::size_t>(coarse.index(i, j))] = allFixed ? 1 : 0;
      }
    }
    level.b = paddedZero(coarse);
    level.x = paddedZero(coarse);
    level.r = paddedZero(coarse);
    Levels.push_back(std::move(level));
    finerFixed = &Levels.back().fixed;
    g = coarse;
  }
}

void Multigrid::galerkin(const BlockStencilMatrix& fine, const std::vector<std::uint8_t>& fineFixed, Level& coarse)
{
  const PaddedGrid& fg = fine.grid();
  const PaddedGrid& cg = coarse.a.grid();
  const int fineSize = fine.stencilSize();
  const int coarseSize = coarse.a.stencilSize();
  parallelFor(0, cg.ny, [&](long long ci) {
    const int ic = static_cast<int>(ci);
    std::vector<Block3> row(static_cast<std::size_t>(coarseSize));
    for (int jc = 0; jc < cg.nx; ++jc)
    {
      const long long node = cg.index(ic, jc);
      std::fill(row.begin(), row.end(), Block3::Zero());
      if (coarse.fixed[static_cast<std::size_t>(node)])
      {
        row[static_cast<std::size_t>(coarse.a.centre())] = Block3::Identity();
      }
      else
      {
        // A_c(I, J) = sum over fine p, q of P(p, I) A(p, q) P(q, J).
        for (const auto& r : coarse.rows.children[static_cast<std::size_t>(ic)])
        {
          for (const auto& c : coarse.columns.children[static_cast<std::size_t>(jc)])
          {
            const long long p = fg.index(r.index, c.index);
            if (fineFixed[static_cast<std::size_t>(p)])
            {
              continue;
            }
            const double wp = r.weight * c.weight;
            for (int k = 0; k < fineSize; ++k)
            {
              const StencilOffset& o = fine.offset(k);
              const int qi = r.index + o.di, qj = c.index + o.dj;
              if (qi < 0 || qi >= fg.ny || qj < 0 || qj >= fg.nx || fineFixed[static_cast<std::size_t>(p + fine.shift(k))])
              {
                continue;
              }
              const Block3 a = fine.block(p, k);
              for (const auto& pr : coarse.rows.parents[static_cast<std::size_t>(qi)])
              {
                if (pr.weight == 0.0)
                {
                  continue;
                }
                for (const auto& pc : coarse.columns.parents[static_cast<std::size_t>(qj)])
                {
                  if (pc.weight > 0.0)
                  {
                    row[static_cast<std::size_t>(coarse.a.slot(pr.index - ic, pc.index - jc))] +=
                      (wp * pr.weight * pc.weight) * a;
                  }
                }
              }
            }
          }
        }
      }
      for (int k = 0; k < coarseSize; ++k)
      {
        coarse.a.setBlock(node, k, row[static_cast<std::size_t>(k)]);
      }
    }
  }, gridGrain(cg, cg.ny));
  invertDiagonalBlocks(coarse.a, coarse.inverseDiagonal);
}

void Multigrid::factorCoarsest()
{
  const BlockStencilMatrix& a = Levels.empty() ? *Fine : Levels.back().a;
  const PaddedGrid& g = a.grid();
  CoarsestNodes.clear();
  std::vector<int> dense(static_cast<std::size_t>(g.nodes()), -1);
  for (int i = 0; i < g.ny; ++i)
  {
    for (int j = 0; j < g.nx; ++j)
    {
      dense[static_cast<std::size_t>(g.index(i, j))] = static_cast<int>(CoarsestNodes.size());
      CoarsestNodes.push_back(g.index(i, j));
    }
  }
  const int n = static_cast<int>(CoarsestNodes.size());
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(3 * n, 3 * n);
  for (int row = 0; row < n; ++row)
  {
    const long long p = CoarsestNodes[static_cast<std::size_t>(row)];
    for (int k = 0; k < a.stencilSize(); ++k)
    {
      const int column = dense[static_cast<std::size_t>(p + a.shift(k))];
      if (column >= 0)
      {
        m.block<3, 3>(3 * row, 3 * column) = a.block(p, k);
      }
    }
  }
  Coarsest.compute(m);
}

void Multigrid::setup(const BlockStencilMatrix& fine, const std::vector<std::uint8_t>& fixed)
{
  if (fine.grid() != FineGrid || fixed != FixedKey || Levels.empty() != (fine.grid().nx * fine.grid().ny <= MaxCoarsestNodes))
  {
    buildStructure(fine.grid(), fixed);
  }
  Fine = &fine;
  invertDiagonalBlocks(fine, FineInverseDiagonal);
  const BlockStencilMatrix* finer = &fine;
  const std::vector<std::uint8_t>* finerFixed = &FineFixed;
  for (Level& level : Levels)
  {
    galerkin(*finer, *finerFixed, level);
    finer = &level.a;
    finerFixed = &level.fixed;
  }
  factorCoarsest();
}

void Multigrid::smooth(const BlockStencilMatrix& a, const std::vector<Block3>& inverseDiagonal,
  const std::vector<std::uint8_t>& fixed, const Eigen::VectorXd& b, Eigen::VectorXd& x, bool forward) const
{
  const PaddedGrid& g = a.grid();
  const int size = a.stencilSize();
  const int centre = a.centre();
  const int bands = (g.ny + BandRows - 1) / BandRows;
  auto relax = [&](int i, int j) {
    const long long p = g.index(i, j);
    if (fixed[static_cast<std::size_t>(p)])
    {
      return;
    }
    Eigen::Vector3d r = b.segment<3>(3 * p);
    const StoredBlock* blocks = a.row(p);
    for (int k = 0; k < size; ++k)
    {
      if (k != centre)
      {
        r.noalias() -= blocks[k].cast<double>() * x.segment<3>(3 * (p + a.shift(k)));
      }
    }
    x.segment<3>(3 * p) = inverseDiagonal[static_cast<std::size_t>(p)] * r;
  };
  for (int pass = 0; pass < 2; ++pass)
  {
    const int colour = forward ? pass : 1 - pass;
    const long long count = (bands - colour + 1) / 2; // bands colour, colour + 2, ...
    const long long grain = gridGrain(g, count);
    parallelFor(0, count, [&](long long k) {
      const int first = (2 * static_cast<int>(k) + colour) * BandRows;
      const int last = std::min(first + BandRows, g.ny) - 1;
      if (forward)
      {
        for (int i = first; i <= last; ++i)
        {
          for (int j = 0; j < g.nx; ++j)
          {
            relax(i, j);
          }
        }
      }
      else
      {
        for (int i = last; i >= first; --i)
        {
          for (int j = g.nx - 1; j >= 0; --j)
          {
            relax(i, j);
          }
        }
      }
    }, grain);
  }
}

void Multigrid::vcycle(int level, const Eigen::VectorXd& b, Eigen::VectorXd& x)
{
  if (level == levels() - 1)
  {
    Eigen::VectorXd rhs(3 * static_cast<Eigen::Index>(CoarsestNodes.size()));
    for (std::size_t k = 0; k < CoarsestNodes.size(); ++k)
    {
      rhs.segment<3>(3 * static_cast<Eigen::Index>(k)) = b.segment<3>(3 * CoarsestNodes[k]);
    }
    const Eigen::VectorXd y = Coarsest.solve(rhs);
    for (std::size_t k = 0; k < CoarsestNodes.size(); ++k)
    {
      x.segment<3>(3 * CoarsestNodes[k]) = y.segment<3>(3 * static_cast<Eigen::Index>(k));
    }
    return;
  }
  const BlockStencilMatrix& a = level == 0 ? *Fine : Levels[static_cast<std::size_t>(level - 1)].a;
  const std::vector<Block3>& inverseDiagonal =
    level == 0 ? FineInverseDiagonal : Levels[static_cast<std::size_t>(level - 1)].inverseDiagonal;
  const std::vector<std::uint8_t>& fixed = level == 0 ? FineFixed : Levels[static_cast<std::size_t>(level - 1)].fixed;
  Eigen::VectorXd& r = level == 0 ? FineResidual : Levels[static_cast<std::size_t>(level - 1)].r;
  Level& coarse = Levels[static_cast<std::size_t>(level)];
  const PaddedGrid& fg = a.grid();
  const PaddedGrid& cg = coarse.a.grid();

  x.setZero();
  for (int s = 0; s < sweeps; ++s)
  {
    smooth(a, inverseDiagonal, fixed, b, x, true);
  }
  a.multiply(x, r);
  r = b - r;

  // Restriction b_c = P^T r, row by coarse row.
  parallelFor(0, cg.ny, [&](long long ci) {
    const int ic = static_cast<int>(ci);
    for (int jc = 0; jc < cg.nx; ++jc)
    {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (const auto& rr : coarse.rows.children[static_cast<std::size_t>(ic)])
      {
        for (const auto& c : coarse.columns.children[static_cast<std::size_t>(jc)])
        {
          const long long p = fg.index(rr.index, c.index);
          if (!fixed[static_cast<std::size_t>(p)])
          {
            sum += (rr.weight * c.weight) * r.segment<3>(3 * p);
          }
        }
      }
      coarse.b.segment<3>(3 * cg.index(ic, jc)) = sum;
    }
  }, gridGrain(cg, cg.ny));
  vcycle(level + 1, coarse.b, coarse.x);

  // Prolongation x += P x_c, row by fine row.
  parallelFor(0, fg.ny, [&](long long fi) {
    const int i = static_cast<int>(fi);
    for (int j = 0; j < fg.nx; ++j)
    {
      const long long p = fg.index(i, j);
      if (fixed[static_cast<std::size_t>(p)])
      {
        continue;
      }
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (const auto& pr : coarse.rows.parents[static_cast<std::size_t>(i)])
      {
        for (const auto& pc : coarse.columns.parents[static_cast<std::size_t>(j)])
        {
          if (pr.weight > 0.0 && pc.weight > 0.0)
          {
            sum += (pr.weight * pc.weight) * coarse.x.segment<3>(3 * cg.index(pr.index, pc.index));
          }
        }
      }
      x.segment<3>(3 * p) += sum;
    }
  }, gridGrain(fg, fg.ny));
  for (int s = 0; s < sweeps; ++s)
  {
    smooth(a, inverseDiagonal, fixed, b, x, false);
  }
}

void Multigrid::apply(const Eigen::VectorXd& r, Eigen::VectorXd& z)
{
  vcycle(0, r, z);
}

} // namespace cloth
