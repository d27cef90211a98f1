// TSPLIB95 files (Reinelt, "TSPLIB - A Traveling Salesman Problem Library",
// ORSA J. Computing 3(4), 1991): symmetric TSP instances (.tsp) and tours
// (.tour, .opt.tour).
//
// Cities are numbered from 0 in file order (TSPLIB's id k is our k-1).
// Distances are TSPLIB's own integer functions, exactly as
// tests/data/README.md gives them (they reproduce every published optimal
// tour): EUC_2D, CEIL_2D, ATT, GEO (degrees TRUNCATED, not rounded: the trap
// that makes ulysses16 measure 7030 instead of 6859), MAN_2D, MAX_2D, and
// EXPLICIT matrices (FULL_MATRIX, UPPER_ROW, LOWER_ROW, UPPER_DIAG_ROW,
// LOWER_DIAG_ROW and their column-wise twins). d(i, i) is 0 for every type.
//
// Malformed files throw InputError naming the file, the line (and column of
// the offending token) and what was expected: unknown keywords or
// EDGE_WEIGHT_TYPEs, a missing DIMENSION, short sections, non-numeric
// tokens, ids out of range or repeated.
#pragma once

#include <cstdint>
#include <istream>
#include <optional>
#include <string>
#include <vector>

#include "planners/tour.hpp"

namespace courier {

class TsplibInstance {
 public:
  enum class Type { euc_2d, ceil_2d, att, geo, man_2d, max_2d, explicit_matrix };

  const std::string& name() const { return name_; }
  Type type() const { return type_; }
  int size() const { return n_; }

  // TSPLIB's distance between cities i and j (from 0).
  std::int64_t distance(int i, int j) const;
  // The same, as a DistanceFunction for planners/ (slow for GEO: use matrix()).
  double operator()(int i, int j) const { return static_cast<double>(distance(i, j)); }
  // All distances, computed once: what the planners should run on.
  DistanceMatrix matrix() const;

  // Node coordinates as read (x, y; GEO: latitude, longitude as DDD.MM);
  // empty for EXPLICIT instances.
  const std::vector<Point>& coordinates() const { return coords_; }

 private:
  friend TsplibInstance parse_tsplib(std::istream& in, const std::string& file);
  std::string name_;
  Type type_ = Type::euc_2d;
  int n_ = 0;
  std::vector<Point> coords_;
  std::vector<std::int64_t> weights_;  // EXPLICIT: n x n, row-major
};

// Reads a .tsp file; `file` names it in error messages.
TsplibInstance read_tsplib(const std::string& path);
TsplibInstance parse_tsplib(std::istream& in, const std::string& file);

// The published optimal tour length (TSPLIB's `solutions` list, every value a
// proven optimum; tests/data/README.md) when the instance is one of the
// list's: its NAME is listed and the number NAME ends with is its DIMENSION,
// as in every TSPLIB name (berlin52: 52 cities). Else nullopt.
std::optional<std::int64_t> published_optimum(const TsplibInstance& instance);

// Reads a TOUR file (cities from 0, in tour order; the tour is closed). If
// `dimension` >= 0 the file's DIMENSION must equal it.
Tour read_tsplib_tour(const std::string& path, int dimension = -1);
Tour parse_tsplib_tour(std::istream& in, const std::string& file, int dimension = -1);

}  // namespace courier
