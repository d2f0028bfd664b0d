#pragma once
/// \file concave.hpp
/// Concave-pocket (trap) detector of the improved-A* paper, and the ImprovedAStarPlanner that uses it.
///
/// Shape-library text format (parsed by ConcaveLibrary::parse; no file I/O in the core):
///   - a line `shape NAME` starts a shape; the following non-empty lines are its rows (top to bottom);
///   - row characters: `#` must be blocked (cells outside the grid count as blocked),
///     `.` must be free and is a pocket cell (marked in the mask), `_` must be free (not marked),
///     `?` don't care; all rows of a shape have the same length; at least one `.` per shape;
///   - lines starting with `;` are comments; blank lines end a shape.
/// Every shape is used in its 8 orientations (4 rotations x mirror), duplicates removed, so a U pocket
/// written opening downwards is also found opening up, left and right (the "C" orientations).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "gridnav/grid.hpp"
#include "gridnav/movingai.hpp"
#include "gridnav/search.hpp"
#include "gridnav/status.hpp"

namespace gridnav {

/// One oriented shape: `cells` row-major, `height` rows of `width` characters from "#._?".
struct ConcaveShape {
  std::string name;        ///< name from the library text, plus "/rN" (rotation) and "m" (mirror) suffixes
  int width = 0;           ///< columns
  int height = 0;          ///< rows
  std::string cells;       ///< row-major pattern characters
  int base = 0;            ///< index of the shape in the text it was generated from
};

/// A parsed shape library: the shapes as written, and all their distinct orientations.
class ConcaveLibrary {
 public:
  ConcaveLibrary() = default;
  /// Parses library text (format above). Returns Success, or ParseError with `err` (line, reason) filled.
  static Status parse(const char* text, std::size_t size, ConcaveLibrary& out, ParseError& err);
  /// The default library (default_concave_library_text()), parsed.
  static ConcaveLibrary default_library();
  const std::vector<ConcaveShape>& base_shapes() const { return base_; }  ///< shapes as written
  const std::vector<ConcaveShape>& shapes() const { return oriented_; }   ///< all distinct orientations
  int max_extent() const { return max_extent_; }  ///< largest width or height of any shape, cells
  bool empty() const { return base_.empty(); }

 private:
  std::vector<ConcaveShape> base_;
  std::vector<ConcaveShape> oriented_;
  int max_extent_ = 0;
};

/// The default shape library text: U pockets (dead-end channels) of interior width 1..5 and depth up to
/// 6 cells (what fits a 7x7 window with its walls), and narrow-mouthed "C" (bottle) pockets.
const char* default_concave_library_text();

/// Marks the free cells lying inside concave pockets: every placement of every oriented shape whose
/// `#`/`.`/`_` constraints hold marks its `.` cells. `window` (paper: 7, the 48 cells around a node)
/// bounds the shape size: a shape wider or taller than `window` gives InvalidArgument, as does
/// window < 3. `mask` is resized to grid.size() (row-major, 1 = in a pocket). Unknown cells count as
/// blocked unless unknown_is_free. This equals the union of the paper's online 7x7 scan over every cell.
Status detect_concave(const Grid& grid, const ConcaveLibrary& library, int window, std::vector<std::uint8_t>& mask,
                      bool unknown_is_free = false);

/// Parameters of the improved A*: the search (24 neighbours, Euclidean h, dynamic L(d), sigma) and the
/// concave detector. Defaults are the paper's: beta = 0.5, sigma = 10, 7x7 window.
struct ImprovedParams {
  /// Search parameters; defaults set by ImprovedParams::paper().
  SearchParams search;
  bool concave = true;  ///< detect concave pockets and add search.node_penalty (sigma) to f* of their cells
  int window = 7;       ///< detector window, cells (odd or even, >= 3)
  /// No sigma inside the pocket that holds the start or the goal: the 4-connected region of flagged cells
  /// around each end is exempted for that query (gridnav's fix; the paper penalises every flagged node, so a
  /// goal in a pocket makes the search exhaust everything cheaper than f* + sigma first). false = the paper.
  bool exempt_endpoint_pockets = true;
  /// The paper's setting: 24 neighbours, Euclidean h, L(d) with beta 0.5, sigma 10, concave on.
  static ImprovedParams paper();
};

/// A* with the improved-A* ingredients. The concave mask is computed once per grid content (cached on
/// Grid::revision()) and passed to AStarPlanner as its penalty mask; time_s of a plan includes the
/// detection when it ran during that call.
class ImprovedAStarPlanner {
 public:
  /// Uses the default shape library.
  explicit ImprovedAStarPlanner(const ImprovedParams& params = ImprovedParams::paper());
  /// Uses the given shape library.
  ImprovedAStarPlanner(const ImprovedParams& params, const ConcaveLibrary& library);
  /// InvalidArgument when the search params are invalid, the window is < 3, or a shape exceeds it.
  Status status() const { return status_; }
  const ImprovedParams& params() const { return params_; }
  const ConcaveLibrary& library() const { return library_; }
  /// Plans from start to goal (cells).
  PlanResult plan(const Grid& grid, Cell2 start, Cell2 goal);
  /// As plan(), reusing `out`'s capacity.
  void plan(const Grid& grid, Cell2 start, Cell2 goal, PlanResult& out);
  /// Plans on a costmap (AStarPlanner::plan(const Costmap&, ...)); pockets are detected on its blocked view
  /// (lethal and inscribed cells), i.e. in the robot's configuration space.
  void plan(const Costmap& costmap, Cell2 start, Cell2 goal, PlanResult& out);
  /// The concave mask used for the last planned grid (row-major bytes; empty before the first plan).
  const std::vector<std::uint8_t>& mask() const { return mask_; }
  /// Seconds spent in the detector during the last plan() call (0 when the cached mask was reused).
  double last_detect_time_s() const { return last_detect_s_; }

 private:
  ImprovedParams params_;
  void plan_impl(const Grid& grid, const Costmap* costmap, Cell2 start, Cell2 goal, PlanResult& out);
  void exempt_pocket(Cell2 c, int w, int h);

  ConcaveLibrary library_;
  AStarPlanner astar_;
  std::vector<std::uint32_t> exempted_;  // mask cells cleared for the current query (restored after it)
  Status status_ = Status::Success;
  std::vector<std::uint8_t> mask_;
  std::uint64_t mask_revision_ = 0;
  int mask_w_ = -1, mask_h_ = -1;
  double last_detect_s_ = 0.0;
};

}  // namespace gridnav
