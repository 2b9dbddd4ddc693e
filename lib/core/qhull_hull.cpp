// qhull's convex hull; see core/qhull_hull.h.
#include "core/qhull_hull.h"

#include <cstdio>

namespace tg {

bool for_each_hull_facet(int dimension, std::vector<coordT>& coordinates,
                         const std::function<void(const facetT&)>& visit) {
  const int count = static_cast<int>(coordinates.size() / static_cast<std::size_t>(dimension));
  qhT context;
  qhT* qh = &context;
  // qhull reports its own errors on errfile; the caller sees only the result.
  FILE* errors = std::fopen("/dev/null", "w");
  qh_zero(qh, errors);
  char command[] = "qhull Qt";
  const int status = qh_new_qhull(qh, dimension, count, coordinates.data(), False, command, nullptr, errors);
  if (status == 0) {
    facetT* facet;
    FORALLfacets { visit(*facet); }
  }
  qh_freeqhull(qh, !qh_ALL);
  int current_long = 0, total_long = 0;
  qh_memfreeshort(qh, &current_long, &total_long);
  if (errors) std::fclose(errors);
  return status == 0;
}

}  // namespace tg
