// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_UNION_FIND_H
#define CGAL_FLOWREP_INTERNAL_UNION_FIND_H

/// \file union_find.h
/// The disjoint-set forest shared by the stages that merge elements by index: the
/// remesher's lattice-point clusters and coincident corners, and the reader's welding
/// of coincident vertices.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

/// Union-find over the indices `0 .. n-1` with path halving. The smallest index of a set
/// is its root, so that the roots, and every result numbered by them, do not depend on
/// the order of the unions.
template <typename Index = std::uint32_t>
struct Union_find
{
  std::vector<Index> parent;

  explicit Union_find(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), Index(0)); }

  Index find(Index i)
  {
    while(parent[i] != i)
      i = parent[i] = parent[parent[i]];
    return i;
  }

  void unite(Index a, Index b)
  {
    a = find(a);
    b = find(b);
    if(a != b)
      parent[(std::max)(a, b)] = (std::min)(a, b);
  }
};

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_UNION_FIND_H
