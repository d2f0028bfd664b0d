// gridnav's 8-neighbour A* and ShortestPathLab's warthog A* on the same MovingAI queries, in one process.
//
// Not part of the gridnav build: bench/bench_warthog.py compiles it against a warthog-core checkout that the
// user provides (warthog is never vendored into gridnav). Both planners solve the same problem (octile
// heuristic, no corner cutting, straight 1, diagonal sqrt(2)); runs are interleaved (the order alternates
// between repetitions) and every query's time is the median over the repetitions, measured with the same
// steady_clock around each planner's query call.
//
// Usage: warthog_compare FILE.map.scen PER_MAP REPEAT
// Prints one tab-separated line per sampled query:
//   index  optimal  gridnav_cost  warthog_cost  gridnav_expansions  warthog_expansions  gridnav_ns  warthog_ns
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <warthog/domain/gridmap.h>
#include <warthog/heuristic/octile_heuristic.h>
#include <warthog/search/gridmap_expansion_policy.h>
#include <warthog/search/problem_instance.h>
#include <warthog/search/search_parameters.h>
#include <warthog/search/solution.h>
#include <warthog/search/unidirectional_search.h>
#include <warthog/util/pqueue.h>

#include "gridnav/movingai.hpp"
#include "gridnav/search.hpp"

namespace {
struct Query {
  int sx, sy, gx, gy;
  double optimal;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s FILE.map.scen PER_MAP REPEAT\n", argv[0]);
    return 2;
  }
  const std::string scen_path = argv[1];
  const int per_map = std::atoi(argv[2]);
  const int repeat = std::atoi(argv[3]);
  if (per_map <= 0 || repeat <= 0 || scen_path.size() < 6) {
    std::fprintf(stderr, "PER_MAP and REPEAT must be positive, FILE must end in .map.scen\n");
    return 2;
  }
  const std::string map_path = scen_path.substr(0, scen_path.size() - 5);

  // gridnav: the map through its own parser.
  std::ifstream mf(map_path, std::ios::binary);
  std::stringstream buf;
  buf << mf.rdbuf();
  const std::string text = buf.str();
  gridnav::Grid grid;
  gridnav::ParseError err;
  if (gridnav::parse_movingai_map(text.data(), text.size(), grid, err) != gridnav::Status::Success) {
    std::fprintf(stderr, "%s:%d: %s\n", map_path.c_str(), err.line, err.message.c_str());
    return 1;
  }

  // The scenarios; the same deterministic sample as bench/bench_astar.py (k evenly spaced, every bucket).
  std::ifstream sf(scen_path);
  std::string line;
  std::getline(sf, line);  // "version 1"
  std::vector<Query> all;
  while (std::getline(sf, line)) {
    std::istringstream ls(line);
    int bucket, w, h;
    std::string name;
    Query q;
    if (ls >> bucket >> name >> w >> h >> q.sx >> q.sy >> q.gx >> q.gy >> q.optimal) all.push_back(q);
  }
  std::vector<Query> qs;
  if (static_cast<int>(all.size()) <= per_map) {
    qs = all;
  } else {
    const double step = static_cast<double>(all.size()) / per_map;
    for (int i = 0; i < per_map; ++i) qs.push_back(all[static_cast<std::size_t>(i * step)]);
  }

  gridnav::AStarPlanner planner;  // defaults: 8 neighbours, octile, no corner cutting
  gridnav::PlanResult result;

  warthog::domain::gridmap wmap(map_path.c_str());
  warthog::search::gridmap_expansion_policy expander(&wmap);
  warthog::heuristic::octile_heuristic heuristic(wmap.width(), wmap.height());
  warthog::util::pqueue_min open;
  warthog::search::unidirectional_search<warthog::heuristic::octile_heuristic,
                                         warthog::search::gridmap_expansion_policy>
      astar(&heuristic, &expander, &open);
  warthog::search::search_parameters par;
  warthog::search::solution sol;

  using clock = std::chrono::steady_clock;
  auto run_gridnav = [&](const Query& q) {
    const auto t0 = clock::now();
    planner.plan(grid, {q.sx, q.sy}, {q.gx, q.gy}, result);
    return std::chrono::duration<double, std::nano>(clock::now() - t0).count();
  };
  auto run_warthog = [&](const Query& q) {
    const auto t0 = clock::now();
    warthog::search::problem_instance pi(expander.get_pack(q.sx, q.sy), expander.get_pack(q.gx, q.gy));
    sol.reset();
    astar.get_path(&pi, &par, &sol);
    return std::chrono::duration<double, std::nano>(clock::now() - t0).count();
  };

  // First pass, untimed: each planner's answer and expansion count per query. It is also the warm-up
  // (gridnav builds its legal-move masks at its first query on a grid, warthog grows its node pool).
  std::vector<double> cg(qs.size()), cw(qs.size());
  std::vector<unsigned long long> eg(qs.size()), ew(qs.size());
  for (std::size_t i = 0; i < qs.size(); ++i) {
    run_gridnav(qs[i]);
    cg[i] = result.found() ? result.cost : -1.0;
    eg[i] = result.expansions;
    run_warthog(qs[i]);
    cw[i] = sol.s_node_ ? sol.sum_of_edge_costs_ : -1.0;
    ew[i] = sol.met_.nodes_expanded_;
  }
  std::vector<std::vector<double>> tg(qs.size()), tw(qs.size());
  for (int r = 0; r < repeat; ++r) {
    for (std::size_t i = 0; i < qs.size(); ++i) {
      if (r % 2 == 0) {
        tg[i].push_back(run_gridnav(qs[i]));
        tw[i].push_back(run_warthog(qs[i]));
      } else {
        tw[i].push_back(run_warthog(qs[i]));
        tg[i].push_back(run_gridnav(qs[i]));
      }
    }
  }
  for (std::size_t i = 0; i < qs.size(); ++i) {
    std::printf("%zu\t%.8f\t%.8f\t%.8f\t%llu\t%llu\t%.0f\t%.0f\n", i, qs[i].optimal, cg[i], cw[i], eg[i], ew[i],
                median(tg[i]), median(tw[i]));
  }
  return 0;
}
