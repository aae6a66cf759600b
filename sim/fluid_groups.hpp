#pragma once
// Connected groups of fluid particles: union-find over the neighbour list's fluid pairs. After it,
// group[a] is the smallest index in a's group. Only pairs whose two particles both satisfy
// joins(index) link; a particle that does not is a group of its own. Serves the PPE's closed
// groups (sim/pressure.cpp) and the air pockets (sim/enclosed_voids.cpp).
#include <algorithm>
#include <vector>

#include "sim/neighbours.hpp"

namespace fibresph {

template <int D, class Joins>
void connected_groups(const NeighbourList<D>& neighbours, int fluid_count, std::vector<int>& group, Joins joins) {
  group.resize(fluid_count);
  for (int a = 0; a < fluid_count; ++a) group[a] = a;
  auto root = [&](int a) {
    while (group[a] != a) a = group[a] = group[group[a]];
    return a;
  };
  // A root points to the smallest index of its group, so the labels do not depend on the order
  // of the joins. a's root is found once per row and follows a's joins.
  for (int a = 0; a < fluid_count; ++a) {
    if (!joins(a)) continue;
    int ra = root(a);
    for (int p = neighbours.begin(a); p < neighbours.end(a); ++p) {
      const int b = neighbours.neighbour(p);
      if (b <= a || b >= fluid_count || !joins(b)) continue;  // each pair once: the list is symmetric
      const int rb = root(b);
      if (ra < rb) {
        group[rb] = ra;
      } else if (rb < ra) {
        group[ra] = rb;
        ra = rb;
      }
    }
  }
  for (int a = 0; a < fluid_count; ++a) group[a] = root(a);
}

}  // namespace fibresph
